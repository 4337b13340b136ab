"""``--report``: the HTML page of a run (plan) and of a catalog (one page per goal, an index).

The pages are built from real kitchen runs, in process; they are checked as XML
(the markup is well-formed), for what they show, and, where Debian's chromium
is installed, rendered by a real browser (its DOM and a screenshot).
"""

from __future__ import annotations

import shutil
import struct
import subprocess
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest

from vbp_asp.cli import exitcodes
from vbp_asp.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
KITCHEN = ROOT / "domains" / "kitchen"
DOMAIN, VIEWS = KITCHEN / "domain.pddl", ROOT / "views" / "kitchen.yaml"
GROUPS = [["required", "elementary"], ["required", "elementary", "spatial"],
          ["required", "elementary", "spatial", "device"]]


@pytest.fixture(scope="module")
def problems(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("problems")
    assert main(["catalog", str(KITCHEN / "catalog.yaml"), "--export", str(out), "-q"]) == 0
    return out


@pytest.fixture(scope="module")
def goal4(problems: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[str]]:
    """The report of kitchen goal 4 and the plan's steps (from ``--plan-file``)."""
    out = tmp_path_factory.mktemp("report")
    report, plan = out / "goal4.html", out / "goal4.plan"
    assert main(["plan", str(DOMAIN), str(problems / "4.pddl"), "--views", str(VIEWS),
                 "--report", str(report), "--plan-file", str(plan), "-q"]) == exitcodes.SOLVED
    steps = [line.strip()[1:-1] for line in plan.read_text().splitlines()
             if line.startswith("(")]
    return report, steps


def _classes(element: ET.Element) -> set[str]:
    return set(element.get("class", "").split())


def _text(element: ET.Element) -> str:
    return " ".join("".join(element.itertext()).split())


def _view_cards(root: ET.Element) -> list[ET.Element]:
    return [e for e in root.iter("section") if "view" in _classes(e)]


def test_the_plan_report_is_well_formed_and_shows_each_view_and_the_plan(
        goal4: tuple[Path, list[str]]) -> None:
    report, steps = goal4
    root = ET.parse(report).getroot()  # well-formed: XML parses it
    cards = _view_cards(root)
    assert len(cards) == 3
    for card, groups in zip(cards, GROUPS):
        shown = [_text(e) for e in card.iter("span") if "group" in _classes(e)]
        assert shown == groups
        assert "mode S" in _text(card) and "solved" in _text(card)
    # View 2 is planned over its object focus (vbp_asp/vbp/focus.py); view 1 never is.
    assert "planned over 11 objects" in _text(cards[1])
    assert "planned over" not in _text(cards[0])
    final = next(e for e in root.iter("section") if "final" in _classes(e))
    assert [_text(li) for li in final.iter("li")] == steps
    assert "cost 8" in _text(final)
    # The last view's plan: the steps of pinned schemas highlighted, switch_on new.
    last = {_text(li): _classes(li) for li in cards[-1].iter("li")}
    assert last["switch_on toaster"] == {"new"}
    assert last["use_toaster toaster white_bread"] == {"pin"}
    assert all(classes == {"new"} for classes in
               [_classes(li) for li in cards[0].iter("li")])  # view 1 has no pins
    svg = next(root.iter("{http://www.w3.org/2000/svg}svg"))
    bars = [g for g in svg.iter("{http://www.w3.org/2000/svg}g") if "bar" in _classes(g)]
    assert len(bars) == 3
    text = report.read_text()
    assert "<script" not in text and "http://" not in text.replace(
        'xmlns="http://www.w3.org/2000/svg"', "")  # self-contained
    assert "domains/kitchen/domain.pddl" in text and "vbp-asp 0.1.0" in text


def test_pins_derived_from_the_records_agree_with_the_programs(problems: Path) -> None:
    """``catalog`` has no programs: its pages derive the pinned schemas from the
    view before; on goal 4 that gives what the views' programs pinned."""
    from vbp_asp.cli.html_report import recorded_pins, report_views
    from vbp_asp.pddl.loader import load_task
    from vbp_asp.vbp.planner import plan_task
    from vbp_asp.vbp.viewsfile import load_views

    task = load_task(DOMAIN, problems / "4.pddl")
    spec = load_views(VIEWS, task)
    programs: list = []
    result = plan_task(task, spec, on_program=lambda p, r: programs.append((p, r)))
    recorded = report_views(result, spec, recorded_pins(programs))
    derived = report_views(result, spec)
    assert [v["pins_source"] for v in derived] == ["none", "derived", "derived"]
    assert [v["pinned_schemas"] for v in derived] == [v["pinned_schemas"] for v in recorded]
    assert recorded[2]["pinned_schemas"] == {"get_out", "put_in", "use_toaster"}


def test_an_unsolvable_run_renders_its_proof(problems: Path, tmp_path: Path) -> None:
    report = tmp_path / "r.html"
    assert main(["plan", str(DOMAIN), str(problems / "0+1.pddl"), "--views", str(VIEWS),
                 "--report", str(report), "-q"]) == exitcodes.UNSOLVABLE
    root = ET.parse(report).getroot()
    text = _text(root)
    assert "unsolvable" in text and "mutually exclusive" in text
    final = next(e for e in root.iter("section") if "final" in _classes(e))
    assert "No plan" in _text(final) and not list(final.iter("li"))
    assert "Why: (hot cola) and (cold cola) cannot hold together (minimal: " in _text(final)


def test_catalog_report_writes_a_page_per_goal_and_an_index(tmp_path: Path) -> None:
    out = tmp_path / "reports"
    assert main(["catalog", str(KITCHEN / "catalog.yaml"), "--only", "4,0+1", "--report",
                 str(out), "-q"]) == exitcodes.SOLVED
    assert sorted(p.name for p in out.iterdir()) == ["goal-0+1.html", "goal-4.html",
                                                     "index.html"]
    index = ET.parse(out / "index.html").getroot()
    rows = [[_text(td) for td in tr.iter("td")] for tr in index.iter("tr")][1:]
    assert [(row[0], row[2], row[3]) for row in rows] == [("4", "solved", "8"),
                                                          ("0+1", "unsolvable", "-")]
    links = {a.get("href") for a in index.iter("a")}
    assert links == {"goal-4.html", "goal-0%2B1.html"}
    unsolvable = _text(ET.parse(out / "goal-0+1.html").getroot())
    assert "unsolvable" in unsolvable and "mutually exclusive" in unsolvable
    assert "goal 0+1" in unsolvable
    solved = ET.parse(out / "goal-4.html").getroot()
    assert [[_text(e) for e in card.iter("span") if "group" in _classes(e)]
            for card in _view_cards(solved)] == GROUPS


def test_report_text_is_escaped_and_a_failed_render_leaves_the_old_file(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, problems: Path) -> None:
    from vbp_asp.cli import html_report
    from vbp_asp.solver.outcome import Status
    from vbp_asp.vbp.result import PlanResult

    page = html_report.report_html(PlanResult(Status.UNSOLVABLE, reason="<b>x</b> & 'y'"),
                                   None, {"problem": "<p>.pddl"})
    ET.fromstring(page)
    assert "<b>x</b>" not in page and "&lt;b&gt;x&lt;/b&gt; &amp; &#x27;y&#x27;" in page
    assert main(["plan", str(DOMAIN), str(problems / "4.pddl"), "--report",
                 str(tmp_path / "no-such-dir" / "r.html"), "-q"]) == exitcodes.INPUT_ERROR
    report = tmp_path / "r.html"
    report.write_text("old")

    def broken(*args: object) -> str:
        raise RuntimeError("render failed")

    monkeypatch.setattr(html_report, "timeline_svg", broken)
    assert main(["plan", str(DOMAIN), str(problems / "4.pddl"), "--views", str(VIEWS),
                 "--report", str(report), "-q"]) == exitcodes.INTERNAL_ERROR
    assert report.read_text() == "old" and sorted(tmp_path.iterdir()) == [report]


# --- a real browser ---------------------------------------------------------------

def _chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None and Path("/usr/bin/chromium").is_file():
        found = "/usr/bin/chromium"
    if found is None:
        pytest.skip("no chromium installed: the report's browser test needs Debian's "
                    "chromium (apt-get install chromium)")
    return found


def _headless(browser: str, profile: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={profile}", *args],
        capture_output=True, text=True, timeout=60, check=False)


class _Text(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.parts: list[str] = []

    def handle_data(self, data: str) -> None:
        self.parts.append(data)


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def test_chromium_renders_the_report(goal4: tuple[Path, list[str]], tmp_path: Path) -> None:
    browser = _chromium()
    report, steps = goal4
    dom = _headless(browser, tmp_path / "profile-dom", "--dump-dom", report.as_uri())
    assert dom.returncode == 0, dom.stderr[-2000:]
    parser = _Text()
    parser.feed(dom.stdout)
    text = " ".join(" ".join(parser.parts).split())
    for view in ("#1 view 1/3", "#2 view 2/3", "#3 view 3/3", "Final plan", "Timeline"):
        assert view in text
    for group in GROUPS[-1]:
        assert group in text
    for step in steps:
        assert step in text

    empty = tmp_path / "empty.html"
    empty.write_text("<!DOCTYPE html><html><head><title>empty</title></head><body></body></html>")
    shots = {}
    for name, page in (("report", report), ("empty", empty)):
        shot = tmp_path / f"{name}.png"
        done = _headless(browser, tmp_path / f"profile-{name}", f"--screenshot={shot}",
                         "--window-size=1200,1600", page.as_uri())
        assert done.returncode == 0 and shot.is_file(), done.stderr[-2000:]
        shots[name] = shot.read_bytes()
    assert _png_size(shots["report"]) == (1200, 1600) == _png_size(shots["empty"])
    # A blank page compresses to almost nothing; the report's text, bars and
    # colours do not.
    assert len(shots["report"]) > 20_000 and len(shots["report"]) > 10 * len(shots["empty"])
