"""MODIFY's offer to a view as a JSON file, for the clingo command-line pipeline.

``vbp-asp plan --keep-programs DIR`` writes ``DIR/view-N.pins.json`` (the offer
view N was given) beside ``DIR/view-N.lp``; ``vbp-asp compile --view N --pins``
reads it back to rebuild that view's program. Format::

    {"offered":    ["get_out", "use_microwave", ...],   # schemas offered
     "considered": ["use_microwave", ...],              # A_C: given to SOLVE before
     "pins": {"use_microwave": [{"?m": "microwave", "?o": "water"}], ...},
     "nogoods":    [[["use_microwave", "microwave", "water"], ...], ...]}

``nogoods`` (only where the recovering chain solved the view again) lists, per
nogood, the view's ground actions an earlier plan had pinned, as
``[schema, object, ...]``.
"""

from __future__ import annotations

import json
from typing import Any

from vbp_asp.errors import OptionError, SourcePos
from vbp_asp.files import read_text
from vbp_asp.task.model import Action, GroundAction, Nogoods, Task
from vbp_asp.vbp.modify import ActionOffer


def offer_to_json(offer: ActionOffer, nogoods: Nogoods = ()) -> dict[str, Any]:
    """The JSON-ready form of an offer and the view's nogoods (sorted, so files
    are deterministic)."""
    data: dict[str, Any] = {
        "offered": sorted(offer.offered),
        "considered": sorted(offer.considered),
        "pins": {name: sorted((dict(sorted(g)) for g in groundings), key=lambda d: sorted(d.items()))
                 for name, groundings in sorted(offer.pins.items())},
    }
    if nogoods:
        data["nogoods"] = [[[step.name, *step.args] for step in sorted(nogood)]
                           for nogood in nogoods]
    return data


def read_offer(path: str, task: Task) -> tuple[ActionOffer, Nogoods]:
    """Read a pins file (the offer and the nogoods) and check its names against ``task``."""
    text = read_text(path)
    start = SourcePos(path, 1, 1)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise OptionError(f"pins file is not JSON: {exc.msg}", SourcePos(path, exc.lineno, exc.colno)) from None
    if not isinstance(data, dict) or not isinstance(data.get("offered"), list):
        raise OptionError("pins file must be an object with a list 'offered'", start)
    schemas = {a.name: a for a in task.actions}
    offered = frozenset(str(n).lower() for n in data["offered"])
    considered = frozenset(str(n).lower() for n in data.get("considered", []))
    unknown = sorted((offered | considered) - schemas.keys())
    if unknown:
        raise OptionError(f"pins file names unknown actions: {', '.join(unknown)}", start)
    pins = {}
    raw_pins = data.get("pins", {})
    if not isinstance(raw_pins, dict):
        raise OptionError("'pins' must be an object: action -> list of bindings", start)
    for name, groundings in raw_pins.items():
        action = schemas.get(str(name).lower())
        if action is None or not isinstance(groundings, list):
            raise OptionError(f"pins for unknown action '{name}' or not a list", start)
        parsed = set()
        for binding in groundings:
            if not isinstance(binding, dict):
                raise OptionError(f"a binding of '{name}' is not an object", start)
            pairs = frozenset((str(k).lower(), str(v).lower()) for k, v in binding.items())
            for param, obj in pairs:
                if param not in action.parameter_names or obj not in task.objects:
                    raise OptionError(f"pin {param}={obj} of '{name}': unknown parameter or object", start)
            parsed.add(pairs)
        pins[action.name] = frozenset(parsed)
    return ActionOffer(offered=offered, pins=pins, considered=considered), \
        _nogoods(data.get("nogoods", []), schemas, task, start)


def _nogoods(raw: object, schemas: dict[str, Action], task: Task, start: SourcePos) -> Nogoods:
    if not isinstance(raw, list):
        raise OptionError("'nogoods' must be a list of lists of ground actions", start)
    nogoods = []
    for nogood in raw:
        if not isinstance(nogood, list):
            raise OptionError("a nogood is not a list of ground actions", start)
        steps = set()
        for step in nogood:
            if not isinstance(step, list) or not step:
                raise OptionError("a nogood's action is not a list [schema, object, ...]", start)
            name, *args = (str(word).lower() for word in step)
            action = schemas.get(name)
            if action is None or len(args) != len(action.parameters) or any(
                    arg not in task.objects for arg in args):
                raise OptionError(f"nogood action ({' '.join([name, *args])}): unknown action, "
                                  f"wrong arity or unknown object", start)
            steps.add(GroundAction(name, tuple(args)))
        nogoods.append(frozenset(steps))
    return tuple(nogoods)
