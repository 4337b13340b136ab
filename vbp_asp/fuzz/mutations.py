"""The mutations of the fuzzer (:mod:`vbp_asp.fuzz`): seeded edits of input files.

:func:`mutate` applies one to three edits chosen by a ``random.Random``, so a
seed reproduces them exactly. The edits aim at every stage of reading input:
bytes (invalid UTF-8, control characters, truncation, empty or binary files)
for the file reader; tokens and brackets (deleted, duplicated, swapped, PDDL
and YAML keywords put in) for the lexers and parsers; whole ``(...)`` groups
moved, dropped or doubled and names swapped or renamed everywhere, which keep
the brackets balanced and so reach the semantic checks and the planner;
lines re-indented for YAML; numbers, case, deep nesting and huge names for
the limits.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable

_TOKEN = re.compile(r"[()\[\]{},]|[^\s()\[\]{},]+|\s+")
_BRACKETS = "()[]{}"
KEYWORDS = (
    "(", ")", "-", "and", "not", "=", "either", "object", "number", "?x", "?", ":action",
    ":parameters", ":precondition", ":effect", ":types", ":objects", ":init", ":goal",
    ":predicates", ":functions", ":constants", ":requirements", ":strips", "define",
    "domain", "problem", ":domain", "forall", "exists", "when", "or", "imply", "increase",
    "decrease", "assign", "total-cost", ":metric", "minimize", ":derived",
    ":durative-action", "at", ">", "<=", "(= (total-cost) 0)", "(not (= ?x ?x))",
    ":", "- ", "[", "]", "{", "}", ",", "null", "~", "[]", "{}", "yes", "on", "'on'",
    "\"\"", "&a", "*a", "!!python/object:os.system", "!!binary", "|", ">-", "---", "...",
    "? ", "%YAML 1.1", "groups:", "views:", "goals:", "combine:", "id:", "goal:",
    "expect:", "unsolvable", "solvable", "domain:", "scene:", "&a [*a]", "&b", "*b",
)
_ODD_BYTES = (b"\xff", b"\xc3", b"\xe2\x82", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\x00",
              b"\x1b[31m", b"\xef\xbb\xbf", b"\r", b"\r\n", b"\t", b"\x0b", b"\x7f",
              "\u00e9".encode(), "\u2028".encode(), "\u00a0".encode(), "\U0001f600".encode())
_NUMBERS = ("-1", "0", "1", "007", "1.5", "1e9", "0x10", "99999999999999999999999", "-0", "nan")


def _words(tokens: list[str]) -> list[int]:
    return [i for i, t in enumerate(tokens) if not t.isspace()]


def _token_edit(rng: random.Random, text: str) -> tuple[str, str]:
    tokens = _TOKEN.findall(text)
    words = _words(tokens)
    if not words:
        return text + rng.choice(KEYWORDS), "append keyword"
    i = rng.choice(words)
    op = rng.choice(("delete", "duplicate", "swap", "swap-adjacent", "keyword", "keyword",
                     "case", "insert-keyword"))
    if op == "delete":
        tokens[i] = ""
    elif op == "duplicate":
        tokens[i] = tokens[i] + " " + tokens[i]
    elif op == "swap":
        j = rng.choice(words)
        tokens[i], tokens[j] = tokens[j], tokens[i]
    elif op == "swap-adjacent":
        k = words.index(i)
        j = words[min(k + 1, len(words) - 1)]
        tokens[i], tokens[j] = tokens[j], tokens[i]
    elif op == "keyword":
        tokens[i] = rng.choice(KEYWORDS)
    elif op == "case":
        tokens[i] = tokens[i].upper() if rng.random() < 0.5 else tokens[i].swapcase()
    else:
        tokens[i] = rng.choice(KEYWORDS) + " " + tokens[i]
    return "".join(tokens), f"token {op} #{i}"


def _bracket_edit(rng: random.Random, text: str) -> tuple[str, str]:
    spots = [i for i, c in enumerate(text) if c in _BRACKETS]
    if spots and rng.random() < 0.6:
        i = rng.choice(spots)
        return text[:i] + text[i + 1:], f"delete bracket @{i}"
    i = rng.randrange(len(text) + 1)
    return text[:i] + rng.choice(_BRACKETS) + text[i:], f"insert bracket @{i}"


def _groups(text: str) -> list[tuple[int, int]]:
    """(start, end) of every balanced ``( ... )`` group outside comments."""
    spans: list[tuple[int, int]] = []
    stack: list[int] = []
    comment = False
    for i, c in enumerate(text):
        if comment:
            comment = c != "\n"
        elif c == ";":
            comment = True
        elif c == "(":
            stack.append(i)
        elif c == ")" and stack:
            spans.append((stack.pop(), i + 1))
    return spans


def _group_edit(rng: random.Random, text: str) -> tuple[str, str]:
    """Delete, duplicate, swap or move whole ``(...)`` groups: the brackets stay
    balanced, so the result often parses and reaches the checks behind the parser."""
    spans = _groups(text)
    if len(spans) < 2:
        return _bracket_edit(rng, text)
    a, b = rng.choice(spans)
    op = rng.choice(("delete", "delete", "duplicate", "swap", "move", "empty"))
    if op == "delete":
        return text[:a] + text[b:], f"delete group @{a}"
    if op == "duplicate":
        return text[:b] + " " + text[a:b] + text[b:], f"duplicate group @{a}"
    if op == "empty":
        return text[:a] + "()" + text[b:], f"empty group @{a}"
    c, d = rng.choice(spans)
    if op == "move":
        if c < a:
            return text[:c] + text[a:b] + " " + text[c:a] + text[b:], f"move group @{a} to @{c}"
        return text[:a] + text[b:], f"delete group @{a}"
    if d <= a or b <= c:  # disjoint: swap them
        (a, b), (c, d) = sorted(((a, b), (c, d)))
        return (text[:a] + text[c:d] + text[b:c] + text[a:b] + text[d:],
                f"swap groups @{a} @{c}")
    return text[:a] + text[b:], f"delete group @{a}"


def _name_edit(rng: random.Random, text: str) -> tuple[str, str]:
    names = sorted({w for w in re.findall(r"[A-Za-z?][\w\-]*", text) if len(w) > 1})
    if len(names) < 2:
        return text, "no names"
    a, b = rng.sample(names, 2)
    pattern = re.compile(rf"(?<![\w\-?]){re.escape(a)}(?![\w\-])")
    if rng.random() < 0.5:  # rename a everywhere to b
        return pattern.sub(b, text), f"rename {a} -> {b}"
    other = re.compile(rf"(?<![\w\-?]){re.escape(b)}(?![\w\-])")
    marker = "\x00swap\x00"
    return (other.sub(a, pattern.sub(marker, text)).replace(marker, b),
            f"swap names {a} <-> {b}")


def _line_edit(rng: random.Random, text: str) -> tuple[str, str]:
    lines = text.split("\n")
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    op = rng.choice(("delete", "duplicate", "swap", "indent", "dedent", "tab", "upper"))
    if op == "delete":
        del lines[i]
    elif op == "duplicate":
        lines.insert(i, lines[i])
    elif op == "swap":
        lines[i], lines[j] = lines[j], lines[i]
    elif op == "indent":
        lines[i] = " " * rng.choice((1, 2, 4)) + lines[i]
    elif op == "dedent":
        lines[i] = lines[i].lstrip()
    elif op == "tab":
        lines[i] = "\t" + lines[i]
    else:
        lines[i] = lines[i].upper()
    return "\n".join(lines), f"line {op} #{i + 1}"


def _number_edit(rng: random.Random, text: str) -> tuple[str, str]:
    spots = [m for m in re.finditer(r"(?<![\w\-])\d+(?![\w\-])", text)]
    if not spots:
        return _token_edit(rng, text)
    m = rng.choice(spots)
    new = rng.choice(_NUMBERS)
    return text[:m.start()] + new + text[m.end():], f"number {m.group()} -> {new}"


def _nest_edit(rng: random.Random, text: str) -> tuple[str, str]:
    depth = rng.choice((50, 300, 3000))
    opener, closer = rng.choice((("(and ", ")"), ("(not ", ")"), ("[", "]"), ("{a: ", "}"),
                                 ("(", ")")))
    i = rng.randrange(len(text) + 1)
    return text[:i] + opener * depth + "x" + closer * depth + text[i:], f"nest {opener!r}x{depth}"


def _case_edit(rng: random.Random, text: str) -> tuple[str, str]:
    if rng.random() < 0.5:
        return text.upper(), "upper-case file"
    return "".join(c.upper() if rng.random() < 0.3 else c for c in text), "random case"


def _huge_edit(rng: random.Random, text: str) -> tuple[str, str]:
    i = rng.randrange(len(text) + 1)
    return text[:i] + " " + "a" * rng.choice((300, 100_000)) + " " + text[i:], "huge name"


_TEXT_EDITS: tuple[tuple[Callable[[random.Random, str], tuple[str, str]], int], ...] = (
    (_token_edit, 10), (_group_edit, 8), (_bracket_edit, 4), (_name_edit, 4), (_line_edit, 4),
    (_number_edit, 2), (_nest_edit, 1), (_case_edit, 1), (_huge_edit, 1),
)


def _byte_edit(rng: random.Random, data: bytes) -> tuple[bytes, str]:
    op = rng.choice(("odd", "odd", "random", "truncate", "truncate"))
    i = rng.randrange(len(data) + 1)
    if op == "truncate":
        return data[:i], f"truncate @{i}"
    blob = rng.choice(_ODD_BYTES) if op == "odd" else bytes(rng.randrange(256) for _ in range(
        rng.randint(1, 8)))
    return data[:i] + blob + data[i:], f"insert bytes {blob!r} @{i}"


def mutate(rng: random.Random, data: bytes) -> tuple[bytes, list[str]]:
    """``data`` with 1-3 random mutations, and their descriptions."""
    roll = rng.random()
    if roll < 0.03:
        blank = rng.choice((b"", b" \n\t\n", b"; only a comment\n", b"# only a comment\n", b"\n"))
        return blank, [f"blank file {blank!r}"]
    if roll < 0.04:
        junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 200)))
        return junk, ["binary junk file"]
    notes: list[str] = []
    text = data.decode("utf-8", "surrogateescape")
    edits, weights = zip(*_TEXT_EDITS)
    for _ in range(rng.choice((1, 1, 1, 2, 2, 3))):
        if rng.random() < 0.15:
            raw, note = _byte_edit(rng, text.encode("utf-8", "surrogateescape"))
            text = raw.decode("utf-8", "surrogateescape")
        else:
            text, note = rng.choices(edits, weights)[0](rng, text)
        notes.append(note)
    return text.encode("utf-8", "surrogateescape"), notes
