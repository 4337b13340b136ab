"""FILTER, the views file and derived views on ADL: precondition and goal formulas,
conditional effects (the ``free`` flag), derived predicates (visibility), on tasks
built by hand with the model classes (no parser)."""

from __future__ import annotations

import dataclasses

import pytest

from tests.task_builder import atom, lit, typed
from vbp_asp.errors import ViewsError
from vbp_asp.task.formula import (
    And,
    Exists,
    Forall,
    Formula,
    Imply,
    Lit,
    Not,
    Or,
    relax,
)
from vbp_asp.task.model import (
    Action,
    ConditionalEffect,
    DerivedPredicate,
    Equality,
    Predicate,
    Task,
    TypedName,
)
from vbp_asp.task.graph import derived_dependencies
from vbp_asp.vbp.derive import derive_hierarchy, hierarchy_yaml
from vbp_asp.vbp.filter import filter_task
from vbp_asp.vbp.viewsfile import parse_views


def L(text: str) -> Lit:
    return Lit(lit(text))


def when(cond=(), add=(), delete=(), variables: str = "", formulas=(), eq=(),
         free: bool = False) -> ConditionalEffect:
    return ConditionalEffect(typed(variables), tuple(lit(c) for c in cond), tuple(eq),
                             tuple(formulas), tuple(atom(a) for a in add),
                             tuple(atom(d) for d in delete), free)


def action(name: str, params: str = "", pre=(), add=(), delete=(), conditions=(), effects=(),
           eq=()) -> Action:
    return Action(name, typed(params), tuple(lit(p) for p in pre), tuple(eq),
                  tuple(atom(a) for a in add), tuple(atom(d) for d in delete),
                  conditions=tuple(conditions), effects=tuple(effects))


def rule(head: str, params: str, body: Formula) -> DerivedPredicate:
    return DerivedPredicate(atom(head), typed(params), body)


def make(predicates: dict[str, int], actions=(), init=(), goal=(), conditions=(), derived=(),
         objects: str = "a b - thing") -> Task:
    preds = {n: Predicate(n, tuple(TypedName(f"?a{i}") for i in range(k)))
             for n, k in predicates.items()}
    return Task("d", "p", {"thing": ("object",)}, {t.name: t.types for t in typed(objects)},
                preds, {}, tuple(actions), frozenset(atom(a) for a in init), {},
                tuple(lit(g) for g in goal), goal_conditions=tuple(conditions),
                derived=tuple(derived))


# -- precondition formulas and the goal ---------------------------------------------------

def test_precondition_formulas_are_relaxed_and_dropped_when_true() -> None:
    either = Or((L("(p ?x)"), L("(q ?x)")))
    neither = Not(Or((L("(p ?x)"), L("(q ?x)"))))
    kept = Imply(L("(p ?x)"), L("(r ?x)"))
    task = make({"p": 1, "q": 1, "r": 1},
                [action("go", "?x - thing", add=["(r ?x)"], conditions=[either, neither, kept])])
    go = filter_task(task, frozenset({"p", "r"})).task.action("go")
    # (or p q) -> true: gone; (not (or p q)) -> (not p); (imply p r) mentions no dropped
    # predicate and stays as written (not in negation normal form)
    assert go.conditions == (L("(not (p ?x))"), kept)
    assert go.conditions[0] == relax(neither, {"p", "r"}.__contains__)


def test_goal_literals_and_goal_formulas() -> None:
    conditions = [Forall(typed("?x - thing"), Or((L("(p ?x)"), L("(q ?x)")))),
                  Exists(typed("?x - thing"), And((L("(p ?x)"), L("(q ?x)"))))]
    task = make({"p": 1, "q": 1}, [action("set", "?x - thing", add=["(p ?x)", "(q ?x)"])],
                goal=["(p a)", "(q b)"], conditions=conditions)
    small = filter_task(task, frozenset({"p"})).task
    assert small.goal == (lit("(p a)"),)
    assert small.goal_conditions == (Exists(typed("?x - thing"), L("(p ?x)")),)
    # nothing of p and q kept: forall over true is true, exists over true is kept
    # (the type might be empty)
    assert filter_task(task, frozenset()).task.goal_conditions == (
        Exists(typed("?x - thing"), And(())),)
    small = filter_task(task, frozenset({"p"})).task
    assert filter_task(small, frozenset({"p"})).task.goal_conditions == small.goal_conditions


# -- conditional effects --------------------------------------------------------------

def carry_task() -> Task:
    """``move`` carries everything ``in`` the case (forall/when) and scuffs what is fragile."""
    effects = [
        when(["(in ?o)"], add=["(at ?o ?to)"], delete=["(at ?o ?from)"], variables="?o - thing"),
        when(add=["(moved)"]),
        when(["(in ?o)"], add=["(scuffed ?o)"], variables="?o - thing",
             formulas=[Or((L("(fragile ?o)"), L("(heavy ?o)")))]),
        when(["(case-at ?to)"], add=["(tired)"], free=True),
    ]
    move = action("move", "?from ?to - thing", pre=["(case-at ?from)"], add=["(case-at ?to)"],
                  delete=["(case-at ?from)"], effects=effects)
    return make({"at": 2, "in": 1, "case-at": 1, "scuffed": 1, "fragile": 1, "heavy": 1,
                 "moved": 0, "tired": 0}, [move])


def test_effect_is_free_exactly_when_its_condition_lost_a_part() -> None:
    task = carry_task()
    keep = frozenset({"at", "in", "case-at", "scuffed", "fragile", "heavy", "moved", "tired"})
    move = filter_task(task, keep - {"moved"}).task.action("move")
    original = task.action("move").effects
    assert move.effects == (original[0], *original[2:])  # nothing of a condition dropped
    assert [e.free for e in move.effects] == [False, False, True]  # free stays free
    carry, moved, scuff, tired = filter_task(task, keep - {"case-at"}).task.action("move").effects
    assert tired.free and tired.literals == ()
    assert not carry.free and not moved.free and not scuff.free
    carry, moved, scuff, tired = filter_task(task, keep - {"in"}).task.action("move").effects
    assert carry.free and carry.literals == () and carry.add_effects == (atom("(at ?o ?to)"),)
    assert scuff.free and scuff.literals == () and not moved.free and tired.free
    assert scuff.formulas == (Or((L("(fragile ?o)"), L("(heavy ?o)"))),)


def test_relaxed_effect_formula_makes_the_effect_free() -> None:
    task = carry_task()
    keep = frozenset({"at", "in", "case-at", "scuffed", "fragile", "moved", "tired"})
    scuff = filter_task(task, keep).task.action("move").effects[2]
    assert scuff.formulas == () and scuff.literals == (lit("(in ?o)"),) and scuff.free
    keep = keep - {"fragile"} | {"heavy"}  # (or fragile heavy): fragile dropped
    scuff = filter_task(task, keep).task.action("move").effects[2]
    assert scuff.formulas == () and scuff.free
    keep = keep - {"in", "fragile"} | {"heavy"}
    scuff = filter_task(task, keep).task.action("move").effects[2]
    assert scuff.formulas == () and scuff.literals == () and scuff.free


def test_effect_atoms_of_dropped_predicates_go_and_an_empty_effect_with_them() -> None:
    task = carry_task()
    move = filter_task(task, frozenset({"case-at", "in", "moved"})).task.action("move")
    assert move.effects == (when(add=["(moved)"]),)
    assert move.add_effects == (atom("(case-at ?to)"),)


def test_action_is_removed_only_without_plain_and_conditional_effects() -> None:
    only_conditional = action("shake", "?x - thing",
                              effects=[when(["(in ?x)"], add=["(scuffed ?x)"])])
    task = make({"in": 1, "scuffed": 1}, [only_conditional])
    result = filter_task(task, frozenset({"scuffed"}))
    assert result.removed_actions == ()
    assert result.task.action("shake").effects == (when(add=["(scuffed ?x)"], free=True),)
    result = filter_task(task, frozenset({"in"}))
    assert result.removed_actions == ("shake",) and result.task.actions == ()


# -- parameters ------------------------------------------------------------------------

def test_parameters_of_kept_formulas_and_effects_are_kept_and_bound() -> None:
    act = action(
        "act", "?f ?e ?q ?g ?d - thing",
        pre=["(p ?d)"], add=["(done)"],
        conditions=[Or((L("(r ?f)"), L("(s ?f)")))],            # ?f: a formula
        effects=[when(eq=[Equality("?o", "?q")], add=["(t ?o)"],  # ?q: an effect equality
                      variables="?o - thing"),
                 when(["(r ?g)"], add=["(u ?e)"]),                 # ?g: condition, ?e: atom
                 when(["(p ?o)"], add=["(v ?o ?d)"], variables="?o - thing")],
        eq=[Equality("?d", "?f", positive=False)])
    task = make({"p": 1, "r": 1, "s": 1, "t": 1, "u": 1, "v": 2, "done": 0}, [act])
    result = filter_task(task, frozenset({"r", "s", "t", "u", "done"}))
    small = result.task.action("act")
    # ?d occurred only in dropped literals (p ?d) and (v ?o ?d): obsolete, with its equality
    assert small.parameter_names == ("?f", "?e", "?q", "?g")
    assert small.equalities == ()
    assert result.bound_parameters["act"] == ("?f", "?e", "?q", "?g")
    result = filter_task(task, frozenset({"t", "done"}))
    assert result.kept_parameters["act"] == ("?q",)  # (or r s) -> true; effect u gone
    assert result.task.action("act").conditions == ()


# -- derived predicates ------------------------------------------------------------------

def derived_task() -> Task:
    rules = [rule("(near ?x)", "?x - thing", L("(at ?x)")),
             rule("(near ?x)", "?x - thing", And((L("(close ?x)"), L("(lit ?x)")))),
             rule("(ready)", "", Forall(typed("?x - thing"), L("(near ?x)"))),
             rule("(calm)", "", Not(L("(loud)")))]
    go = action("go", "?x - thing", pre=["(near ?x)", "(at ?x)"], add=["(at ?x)"],
                conditions=[Or((L("(ready)"), L("(calm)"))),
                            Exists(typed("?y - thing"), And((L("(near ?y)"), L("(close ?y)"))))],
                effects=[when(["(near ?x)"], add=["(lit ?x)"])])
    return make({"at": 1, "close": 1, "lit": 1, "loud": 0, "near": 1, "ready": 0, "calm": 0},
                [go], goal=["(ready)", "(at a)"], derived=rules)


def test_derived_dependencies_are_transitive() -> None:
    assert derived_dependencies(derived_task()) == {
        "near": frozenset({"at", "close", "lit"}),
        "ready": frozenset({"near", "at", "close", "lit"}),
        "calm": frozenset({"loud"})}


def test_derived_predicate_is_visible_only_with_everything_it_depends_on() -> None:
    task = derived_task()
    small = filter_task(task, frozenset({"at", "close", "lit", "near", "ready", "calm"})).task
    # calm needs loud: invisible, its literal true in the relaxed formula -- (or ready true)
    assert [r.head.predicate for r in small.derived] == ["near", "near", "ready"]
    assert small.derived == task.derived[:3]  # visible rules stay unchanged
    assert "calm" not in small.predicates and "near" in small.predicates
    assert small.action("go").conditions == task.action("go").conditions[1:]
    # lit dropped: near is invisible, and so is ready (through near), though both are kept
    small = filter_task(task, frozenset({"at", "close", "near", "ready", "calm", "loud"})).task
    assert [r.head.predicate for r in small.derived] == ["calm"]
    assert set(small.predicates) == {"at", "close", "calm", "loud"}
    go = small.action("go")
    assert go.preconditions == (lit("(at ?x)"),)
    assert go.conditions == (Exists(typed("?y - thing"), L("(close ?y)")),)
    assert go.effects == ()  # (lit ?x) dropped: the effect goes
    assert small.goal == (lit("(at a)"),)


def test_derived_predicate_not_kept_is_invisible_even_with_its_dependencies() -> None:
    task = derived_task()
    small = filter_task(task, frozenset({"at", "close", "lit", "ready", "loud", "calm"})).task
    assert [r.head.predicate for r in small.derived] == ["calm"]  # ready needs near
    effect, = small.action("go").effects
    assert effect.free and effect.literals == ()  # the condition (near ?x) was dropped
    # (or ready calm): ready counts as dropped, so true; near as well
    assert small.action("go").conditions == (Exists(typed("?y - thing"), L("(close ?y)")),)


# -- the identity and STRIPS --------------------------------------------------------------

@pytest.mark.parametrize("make_task", [carry_task, derived_task])
def test_every_predicate_is_the_identity_on_adl(make_task) -> None:
    task = make_task()
    result = filter_task(task, frozenset(task.predicates))
    small = result.task
    assert result.removed_actions == ()
    assert small.actions == task.actions and small.derived == task.derived
    assert small.goal == task.goal and small.goal_conditions == task.goal_conditions
    assert small.predicates == task.predicates and small.init == task.init
    assert result.kept_parameters == {a.name: a.parameter_names for a in task.actions}


def test_strips_task_stays_strips() -> None:
    strips = make({"p": 1, "q": 1}, [action("set", "?x - thing", pre=["(q ?x)"], add=["(p ?x)"])],
                  goal=["(p a)"])
    small = filter_task(strips, frozenset({"p"})).task
    assert small.is_strips and small.action("set") == action("set", "?x - thing", add=["(p ?x)"])


# -- views: derived predicates no group lists ----------------------------------------------

VIEWS = """
groups:
  place: [at]
  light: [close, lit]
  noise: [loud]
views:
  - [place]
  - [place, light]
  - [place, light, noise]
"""


def test_unlisted_derived_predicates_enter_with_their_basic_predicates() -> None:
    spec = parse_views(VIEWS, derived_task())
    first = {p: v.index for v in reversed(spec.views) for p in v.predicates}
    assert first == {"at": 1, "close": 2, "lit": 2, "near": 2, "ready": 2, "loud": 3, "calm": 3}
    assert spec.groups == (("place", ("at",)), ("light", ("close", "lit")), ("noise", ("loud",)))
    assert spec.views[-1].predicates == frozenset(derived_task().predicates)


def test_listed_derived_predicate_stays_in_its_group() -> None:
    text = VIEWS.replace("place: [at]", "place: [at, calm]")
    spec = parse_views(text, derived_task())
    assert "calm" in spec.views[0].predicates and "near" not in spec.views[0].predicates


def test_unlisted_basic_predicate_is_still_an_error() -> None:
    with pytest.raises(ViewsError) as info:
        parse_views(VIEWS.replace("noise: [loud]", "noise: [at2]").replace("at2", "close2"),
                    derived_task())
    assert "unknown predicate 'close2'" in str(info.value)
    with pytest.raises(ViewsError) as info:
        parse_views(VIEWS.replace("light: [close, lit]", "light: [lit]"), derived_task())
    assert str(info.value).endswith("predicates of the domain in no group: close")


# -- derived views on a briefcase -----------------------------------------------------------

def briefcase(take_out_needs_delivery: bool = False) -> Task:
    """Letters start in the case; ``move`` carries everything ``in`` it (forall/when)
    and breaks what is fragile; ``all-home``: every letter at its destination."""
    carry = when(["(in ?o)"], add=["(at ?o ?to)"], delete=["(at ?o ?from)"],
                 variables="?o - thing")
    crush = when(["(in ?o)", "(fragile ?o)"], add=["(broken ?o)"], variables="?o - thing")
    move = action("move", "?from ?to - thing", pre=["(case-at ?from)", "(road ?from ?to)"],
                  add=["(case-at ?to)"], delete=["(case-at ?from)"], effects=[carry, crush])
    take_out = action("take-out", "?o - thing", pre=["(in ?o)"], delete=["(in ?o)"],
                      conditions=[L("(delivered ?o)")] if take_out_needs_delivery else [])
    wrap = action("wrap", "?o - thing", delete=["(fragile ?o)"])
    rules = [rule("(delivered ?o)", "?o - thing",
                  Exists(typed("?l - thing"), And((L("(dest ?o ?l)"), L("(at ?o ?l)"))))),
             rule("(all-home)", "", Forall(typed("?o - thing"), L("(delivered ?o)"))),
             rule("(linked ?a ?b)", "?a ?b - thing", L("(road ?a ?b)"))]
    return make({"at": 2, "in": 1, "case-at": 1, "road": 2, "dest": 2, "fragile": 1,
                 "broken": 1, "delivered": 1, "all-home": 0, "linked": 2},
                [move, take_out, wrap], goal=["(all-home)"], derived=rules)


def test_briefcase_hierarchy_puts_the_condition_no_earlier_than_its_effect() -> None:
    hierarchy = derive_hierarchy(briefcase())
    assert [level.predicates for level in hierarchy.levels] == [
        ("all-home", "at", "case-at", "delivered"), ("in",)]
    assert hierarchy.levels[0].goal == ("all-home", "at")
    assert hierarchy.static == ("dest", "linked", "road")
    # broken only serves no goal; the condition fragile of the effect on it neither
    assert hierarchy.irrelevant == ("broken", "fragile")
    assert [str(w) for w in hierarchy.levels[1].witnesses] == ["move changes at and reads in"]
    spec = hierarchy.spec(briefcase())
    assert parse_views(hierarchy_yaml(hierarchy, "briefcase"), briefcase()) == spec
    owners = sorted(p for _, members in spec.groups for p in members)
    assert owners == sorted(briefcase().predicates)


def test_briefcase_hierarchy_is_deterministic() -> None:
    task = briefcase()
    shuffled = dataclasses.replace(task, actions=task.actions[::-1], derived=task.derived[::-1])
    assert derive_hierarchy(shuffled) == derive_hierarchy(task)


def test_derived_precondition_stands_for_its_basic_predicates() -> None:
    # take-out reading (delivered ?o) reads at: in and at constrain each other
    hierarchy = derive_hierarchy(briefcase(take_out_needs_delivery=True))
    assert [level.predicates for level in hierarchy.levels] == [
        ("all-home", "at", "case-at", "delivered", "in")]
    assert hierarchy.note.startswith("no useful hierarchy: all 3 relevant fluents")
