"""``--report``: a self-contained HTML page per run (the paper's Fig. 2, with the run's numbers).

The page shows the run (inputs, version, status, cost, time, reason), a
timeline of every view solved (:mod:`vbp_asp.cli.html_svg`), each view solved
with its groups, what FILTER removed and MODIFY pinned, its plan, mode, cost,
time and proof, and the final validated plan. It is built from the dicts of
``--json`` (:func:`vbp_asp.cli.report.result_json`, :func:`~vbp_asp.cli.report.view_json`),
one per view solved (``PlanResult.attempts``). Inline CSS and SVG, no script,
no external resource; every text is escaped; the markup is also well-formed XML.

Which steps of a view's plan are instances of MODIFY's pins: a schema that
MODIFY pinned may only be used as one of its partial groundings, so a step is a
pinned instance exactly when its schema is pinned. ``vbp-asp plan`` hands the
pins of each view's program (:func:`recorded_pins`); without them (``catalog``)
the pinned schemas are derived as MODIFY derives them, from the plan of the view
before (with its other plans within its cost where the offer was widened). The
views of the optimum's proof pin unions that no record holds: there the page
gives the count only.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from html import escape
from pathlib import Path
from typing import Any

from vbp_asp import __version__
from vbp_asp.cli.html_svg import legend_html, timeline_svg
from vbp_asp.cli.report import result_json, view_json
from vbp_asp.files import write_atomic
from vbp_asp.task.model import Pins
from vbp_asp.vbp.program import ViewProgram
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.views import ViewSpec

CSS = """
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
 color:#1d2330;background:#eef1f5;margin:0;padding:24px}
main{max-width:1160px;margin:0 auto}
h1{font-size:22px;margin:0 0 4px}h2{font-size:17px;margin:28px 0 10px}
h3{font-size:15px;margin:0 0 8px;display:flex;flex-wrap:wrap;gap:6px;align-items:center}
.card{background:#fff;border:1px solid #d9dee6;border-radius:8px;padding:14px 16px}
.sub{color:#5a6475;margin:0 0 12px}
.stats{display:flex;flex-wrap:wrap;gap:10px;margin:12px 0}
.stat{background:#f6f8fb;border:1px solid #e1e5ec;border-radius:6px;padding:6px 12px;min-width:92px}
.stat .k{display:block;font-size:11px;text-transform:uppercase;letter-spacing:.04em;color:#6b7585}
.stat .v{font-size:18px;font-weight:600}
table{border-collapse:collapse}
.kv td,.kv th{padding:2px 10px 2px 0;vertical-align:top;text-align:left}
.kv th{color:#5a6475;font-weight:500;white-space:nowrap}
code,.mono,.plan li{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:12.5px}
.reason{background:#fff8e6;border-left:4px solid #e0a42b;padding:8px 12px;margin:10px 0 0}
.views{display:grid;grid-template-columns:repeat(auto-fill,minmax(350px,1fr));gap:14px}
.view.superseded{opacity:.8;background:#fafbfc}
.badge{font-size:11px;font-weight:600;border-radius:10px;padding:1px 8px;background:#e4e8ee;
 color:#333}
.s-solved,.s-solved-optimally{background:#d7f0df;color:#17602f}
.s-unsolvable,.s-failed,.s-error{background:#f8dcd9;color:#8c2118}
.s-timeout,.s-unsupported{background:#fbe8cc;color:#83500a}
.group{display:inline-block;background:#e7eefa;color:#23467a;border-radius:4px;
 padding:0 7px;margin:0 4px 4px 0;font-size:12.5px}
.plan{margin:8px 0 0;padding-left:30px}
.plan li{padding:1px 6px;border-radius:3px;margin:1px 0}
.plan li{border-left:3px solid transparent}
.plan li.pin,.tag.pin{background:#dce8f8;border-left:3px solid #2f6db5}
.plan li.new,.tag.new{background:#fdf0d5;border-left:3px solid #d99a22}
.plan li.step{background:#f1f4f8}
.tag{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:12px;padding:1px 6px;
 border-radius:3px}
.plan .n{font-weight:700}
.note{color:#5a6475;font-size:12.5px}
.proof{font-size:12.5px;color:#334}
details{margin-top:6px}summary{cursor:pointer;color:#2f5d99;font-size:12.5px}
.timeline text{font:12px system-ui,"DejaVu Sans",sans-serif;fill:#1d2330}
.timeline text.in{fill:#fff;font-weight:600}.timeline text.tick{fill:#5a6475;font-size:11px}
.timeline text.lane{font-weight:600}
.legend{font-size:12.5px;color:#444}.key{margin-right:14px;white-space:nowrap}
.swatch{display:inline-block;width:12px;height:12px;border-radius:2px;margin-right:5px;
 vertical-align:-1px}.swatch.back{height:0;border-top:2px solid #c8463d;width:16px;border-radius:0}
.final .plan li{background:#f1f4f8}
a{color:#2f5d99}
.index td,.index th{padding:5px 12px;border-bottom:1px solid #e1e5ec;text-align:left}
.index td.num{text-align:right;font-variant-numeric:tabular-nums}
"""


def _e(value: object) -> str:
    return escape(str(value), quote=True)


def recorded_pins(programs: Iterable[tuple[ViewProgram, ViewResult]]) -> dict[int, Pins]:
    """The pins of each view's program, by the ``id`` of its record (``on_program``'s pairs)."""
    return {id(record): program.pins for program, record in programs}


def _groups(spec: ViewSpec | None, record: ViewResult) -> Sequence[str]:
    if spec is None or not 0 < record.index <= len(spec.views):
        return ()
    return spec.views[record.index - 1].groups


def _pinned(record: ViewResult, before: Sequence[ViewResult],
            pins: Mapping[int, Pins] | None) -> tuple[set[str] | None, str, list[str]]:
    """The schemas MODIFY pinned for ``record`` (None: not known), where that
    comes from, and the pins' partial groundings when recorded."""
    if pins is not None and id(record) in pins:
        recorded = pins[id(record)]
        listing = [f"{name}(" + ", ".join(f"{p}={o}" for p, o in sorted(grounding)) + ")"
                   for name in sorted(recorded) for grounding in
                   sorted(recorded[name], key=sorted)]
        return {n for n, g in recorded.items() if g}, "recorded", listing
    if record.actions_pinned == 0:
        return set(), "none", []
    if record.bound is not None:
        return None, "the proof's unions are not recorded", []
    prev = next((r for r in reversed(before) if r.index == record.index - 1
                 and r.bound is None and not r.unrestricted), None)
    if prev is None:
        return None, "not recorded", []
    handed = (*prev.plan, *prev.outcome.alternatives) if record.widened else prev.plan
    free = {s.name for s in handed if not s.args}
    return {s.name for s in handed} - free, "derived", []


def report_views(result: PlanResult, spec: ViewSpec | None,
                 pins: Mapping[int, Pins] | None = None) -> list[dict[str, Any]]:
    """One dict per view solved, in order: ``view_json``'s record plus its
    number, start (seconds after the run began), whether it belongs to the
    chain that gave the result, and the pinned schemas (:func:`_pinned`)."""
    records = result.attempts or result.views
    chain = {id(r) for r in result.views}
    views = []
    for number, record in enumerate(records, start=1):
        view = view_json(record, _groups(spec, record))
        pinned, source, listing = _pinned(record, records[:number - 1], pins)
        view.update(number=number, start=record.started, seconds=record.seconds,
                    in_chain=id(record) in chain, pinned_schemas=pinned, pins_source=source,
                    pins_listing=listing)
        views.append(view)
    return views


def _status(status: str) -> str:
    return f'<span class="badge s-{_e(status)}">{_e(status)}</span>'


def _steps(steps: Sequence[Mapping[str, Any]], pinned: set[str] | None) -> str:
    if not steps:
        return '<p class="note">no plan</p>'
    items = []
    for step in steps:
        kind = "step" if pinned is None else "pin" if step["name"] in pinned else "new"
        mark = "pinned instance" if kind == "pin" else "new in this view" if kind == "new" else ""
        args = " ".join(step["args"])
        items.append(f'<li class="{kind}" title="{_e(mark)}"><span class="n">{_e(step["name"])}'
                     f'</span> {_e(args)}</li>')
    return f'<ol class="plan">{"".join(items)}</ol>'


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}{'' if n == 1 else 's'}"


def _row(key: str, value: str) -> str:
    return f"<tr><th>{_e(key)}</th><td>{value}</td></tr>"


def _names(names: Sequence[str], empty: str = "none") -> str:
    return _e(", ".join(names)) if names else f'<span class="note">{_e(empty)}</span>'


def _view_card(view: Mapping[str, Any], view_count: int) -> str:
    kind = ("chain" if view["in_chain"] else "proof" if view["proof_bound"] is not None
            else "superseded")
    tags = [f'<span class="badge">mode {_e(view["mode"])}</span>', _status(view["status"])]
    if view["unrestricted"]:
        tags.append('<span class="badge">full task, no MODIFY</span>')
    if view["proof_bound"] is not None:
        tags.append(f'<span class="badge">proof: plans of cost &lt;= {_e(view["proof_bound"])}'
                    f'</span>')
    if view["nogoods"]:
        tags.append(f'<span class="badge">alternative {_e(view["alternative"])} '
                    f'({_e(view["nogoods"])} nogoods)</span>')
    if view["widened"]:
        tags.append('<span class="badge">unions pinned</span>')
    if view.get("focus") is not None:
        tags.append(f'<span class="badge">planned over {_e(view["focus"])} objects</span>')
    if view["proof_bound"] is None:
        tags.append(f'<span class="badge">{"final chain" if view["in_chain"] else "replaced"}'
                    f'</span>')
    groups = "".join(f'<span class="group">{_e(g)}</span>' for g in view["groups"]) or \
        '<span class="note">one view: every predicate</span>'
    pinned, source = view["pinned_schemas"], view["pins_source"]
    count = view["actions_pinned"]
    pin_text = _count(count, "partial grounding")
    if pinned:
        pin_text += f" of {_e(', '.join(sorted(pinned)))}"
    if not count:
        pin_text = '<span class="note">none: every schema offered is unrestricted</span>'
    elif source in ("recorded", "derived"):
        origin = ("from the view&#39;s program" if source == "recorded"
                  else "schemas derived from the plan of the view before")
        pin_text += f' <span class="note">({origin})</span>'
    elif source != "none":
        pin_text += f' <span class="note">(which: {_e(source)})</span>'
    cost = "-" if view["cost"] is None else str(view["cost"])
    proven = " (optimality proven)" if view["optimality_proven"] else ""
    rows = [
        _row("groups", groups),
        _row("predicates", f'{len(view["predicates"])} <details><summary>show</summary>'
                           f'<span class="mono">{_names(view["predicates"])}</span></details>'),
        _row("schemas offered", _e(view["actions_offered"]) + ' <span class="note">after FILTER'
                                '</span>'),
        _row("removed by FILTER", f'{len(view["actions_removed"])}: '
                                  f'{_names(view["actions_removed"])}'),
        _row("pinned by MODIFY", pin_text),
        _row("cost", _e(cost + proven)),
        _row("horizon", _e(view["horizon"])),
        _row("time", _e(f'{view["seconds"]:.3f} s (grounding {view["ground_seconds"]:.3f} s, '
                        f'solving {view["solve_seconds"]:.3f} s)')),
        _row("clingo", _e(f'{view["shots"]} shots, {view["choices"]} choices, '
                          f'{view["conflicts"]} conflicts, {view["ground_rules"]} rules')),
    ]
    if view["searched_states"]:
        rows.append(_row("state-space search", _e(f'{view["searched_states"]} states')))
    if view["proof"]:
        rows.append(_row("proof", f'<span class="proof">{_e(view["proof"])}</span>'))
    if view["reason"]:
        rows.append(_row("reason", f'<span class="proof">{_e(view["reason"])}</span>'))
    listing = ""
    if view["pins_listing"]:
        listing = (f'<details><summary>MODIFY&#39;s pins ({len(view["pins_listing"])})</summary>'
                   f'<p class="mono">{"<br/>".join(_e(p) for p in view["pins_listing"])}</p>'
                   f'</details>')
    name = "full task" if view["unrestricted"] else f'view {view["index"]}/{view_count}'
    return (f'<section class="card view {kind}" id="view-{_e(view["number"])}">'
            f'<h3>#{_e(view["number"])} {_e(name)} {"".join(tags)}</h3>'
            f'<table class="kv">{"".join(rows)}</table>{listing}'
            f'<p class="note">plan ({_count(len(view["plan_steps"]), "step")}, '
            f'cost {_e(cost)}):</p>'
            f'{_steps(view["plan_steps"], pinned)}</section>')


def _page(title: str, body: str) -> str:
    return ("<!DOCTYPE html>\n"
            f'<html lang="en"><head><meta charset="utf-8"/>'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"/>'
            f"<title>{_e(title)}</title><style>{CSS}</style></head>"
            f"<body><main>{body}</main></body></html>\n")


def report_html(result: PlanResult, spec: ViewSpec | None, inputs: Mapping[str, Any],
                pins: Mapping[int, Pins] | None = None, title: str = "",
                explanation: Mapping[str, Any] | None = None) -> str:
    """The report page of one run; ``inputs``: what was planned (shown as given:
    ``domain``, ``problem``, ``views``; or ``catalog``, ``goal``, ...);
    ``explanation``: an unsolvable goal's minimal conflict (``explain``'s JSON)."""
    data = result_json(result, spec, {k: str(v) for k, v in inputs.items() if v is not None})
    views = report_views(result, spec, pins)
    view_count = len(spec.views) if spec is not None else max((v["index"] for v in views),
                                                              default=1)
    cost = "-" if data["cost"] is None else str(data["cost"])
    stats = [("status", _status(data["status"])), ("cost", _e(cost)),
             ("time", _e(f'{result.seconds:.2f} s')), ("views solved", _e(len(views))),
             ("backtracks", _e(data["backtracks"]))]
    facts = [_row(k, f'<code>{_e(v)}</code>') for k, v in data["inputs"].items()]
    facts.append(_row("tool", _e(f'{data["tool"]} {data["version"]}')))
    facts.append(_row("cost kind", _e(data["cost_kind"])))
    if data["stopped"]:
        facts.append(_row("stopped by", _e(data["stopped"])))
    last_proof = data["views"][-1]["proof"] if data["views"] else ""
    notes = []
    if data["reason"]:
        notes.append(f'<p class="reason"><b>reason:</b> {_e(data["reason"])}</p>')
    if last_proof and last_proof != data["reason"]:
        notes.append(f'<p class="reason"><b>proof of the last view:</b> {_e(last_proof)}</p>')
    heading = title or f'vbp-asp: {Path(str(data["inputs"].get("problem", "run"))).name}'
    header = (f'<header class="card"><h1>{_e(heading)}</h1>'
              f'<p class="sub">view-based planning run report</p>'
              f'<div class="stats">{"".join(_stat(k, v) for k, v in stats)}</div>'
              f'<table class="kv">{"".join(facts)}</table>{"".join(notes)}</header>')
    timeline = (f'<h2>Timeline</h2><div class="card">{timeline_svg(views, result.seconds)}'
                f'{legend_html(views)}<p class="note">Each bar starts when its view began, seconds '
                f'after the run began; the gaps are time outside the views (MODIFY&#39;s '
                f'offers, validation).</p></div>')
    cards = "".join(_view_card(v, view_count) for v in views)
    legend = ('<p class="note">Plan steps: <span class="tag pin">pinned instance</span> (an '
              'instance of one of MODIFY&#39;s partial groundings, from a step of the view '
              'before) and <span class="tag new">new in this view</span> (its schema was not '
              'pinned: FILTER had removed it from the views before, or view 1); plain where '
              'the pins are not known.</p>')
    return _page(heading, header + timeline + f"<h2>Views</h2>{legend}"
                 f'<div class="views">{cards}</div>' + _final(data, explanation))


def _stat(key: str, value: str) -> str:
    return f'<div class="stat"><span class="k">{_e(key)}</span><span class="v">{value}</span></div>'


def _final(data: Mapping[str, Any], explanation: Mapping[str, Any] | None = None) -> str:
    if data["plan_steps"]:
        body = (f'<p>{_count(len(data["plan_steps"]), "step")}, cost <b>{_e(data["cost"])}</b> '
                f'({_e(data["cost_kind"])}), validated on the full task.</p>'
                f'{_steps(data["plan_steps"], None)}')
    else:
        body = (f'<p>No plan: {_status(data["status"])}</p>'
                + (f'<p class="proof">{_e(data["reason"])}</p>' if data["reason"] else "")
                + _why(explanation))
    return f'<h2>Final plan</h2><section class="card final">{body}</section>'


def _why(explanation: Mapping[str, Any] | None) -> str:
    """The minimal conflict of an unsolvable goal, as ``vbp-asp explain`` finds it."""
    if not explanation or explanation.get("status") != "unsolvable":
        return ""
    minimal = ("minimal: without any one of them a plan exists" if explanation["minimal"]
               else "not proven minimal: " + ", ".join(explanation["unsettled"])
               + " not settled in time")
    return (f'<p><b>Why:</b> {_e(" and ".join(explanation["conflict"]))} cannot hold '
            f'together ({_e(minimal)}).</p><p class="proof">{_e(explanation["proof"])}</p>')


def write_report(path: str | Path, result: PlanResult, spec: ViewSpec | None,
                 inputs: Mapping[str, Any], pins: Mapping[int, Pins] | None = None,
                 title: str = "", explanation: Mapping[str, Any] | None = None) -> None:
    """Write the report page of one run to ``path``, atomically."""
    write_atomic(path, report_html(result, spec, inputs, pins, title, explanation))


def report_file_name(export_name: str) -> str:
    """A goal's report file: its export file name (safe, and unique within the
    catalog) with ``.html``, prefixed so that no goal's page is ``index.html``."""
    return "goal-" + Path(export_name).with_suffix(".html").name


def index_html(catalog: str, rows: Sequence[Mapping[str, Any]]) -> str:
    """The catalog's index page: one row per goal (``id``, ``description``,
    ``status``, ``cost``, ``seconds``, ``expect``, ``as_expected``, ``file``)."""
    from urllib.parse import quote

    cells = []
    for row in rows:
        cost = "-" if row["cost"] is None else row["cost"]
        cells.append(f'<tr><td><a href="{_e(quote(row["file"]))}">{_e(row["id"])}</a></td>'
                     f'<td>{_e(row["description"])}</td><td>{_status(row["status"])}</td>'
                     f'<td class="num">{_e(cost)}</td><td class="num">{row["seconds"]:.2f}</td>'
                     f'<td>{_e(row["expect"])}</td><td>{"yes" if row["as_expected"] else "NO"}'
                     f'</td><td><a href="{_e(quote(row["file"]))}">report</a></td></tr>')
    table = ('<table class="index"><thead><tr><th>goal</th><th>description</th><th>status</th>'
             '<th>cost</th><th>seconds</th><th>expected</th><th>ok</th><th></th></tr>'
             f'</thead><tbody>{"".join(cells)}</tbody></table>')
    body = (f'<header class="card"><h1>vbp-asp catalog: {_e(catalog)}</h1>'
            f'<p class="sub">{len(rows)} goals, vbp-asp {_e(__version__)}</p>{table}</header>')
    return _page(f"vbp-asp catalog {catalog}", body)
