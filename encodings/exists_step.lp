% exists_step.lp -- program part `step(t)` for mode S: relaxed exists-step plans.
%
% The actions of one step run in the fixed order aid/2 (the driver numbers the
% candidate actions by their relaxed-planning-graph layer), and each one sees the
% effects of those before it in the same step. So a step is a sequence of
% distinct actions, each executable when it runs: serialising the steps in aid
% order gives a sequential plan, and every sequential plan is one with one action
% per step, so no plan is lost. Far fewer steps are needed than with the
% forall-step semantics when causal chains follow the order.
% Per fluent F the actions that change it are chained in aid order (facts
% first/2, next/3, last/2 and chained(F) for every chained fluent, from the
% driver), so the encoding is linear. An action that only reads F sees it as the
% next changer does before it runs (reads(F,R,B)), or as the step leaves it
% (readslast(F,R)): the chains are as deep as F's changers, not its readers (IPC,
% 97 STRIPS instances, mode S: the same 92 solved, cost sum 2 114 -> 2 101 against
% chaining every reader; miconic-61 10.3 -> 6.8 s, freecell-4 2.2 -> 5.5 s).
% Replaces transition.lp's holds/2 rules (load one of the two).
% Reads:  candidate/1, pre/2, npre/2, add/2, del/2, cost/2, first(F,A), next(F,A,B),
%         last(F,A) (A's position in F's chain), chained/1, reads/3, readslast/2,
%         holds/2, and the groups
%         of interchangeable actions (merged/1, opre/2, alts/1, alt1/2, altn/2,
%         altpre/3, altnot/2: vbp_asp/asp/groups.py).
% Writes: occurs(A,t), val(F,A,t) (F holds just before A runs in step t), the
%         external inactive(t) (the driver switches off steps beyond the horizon),
%         holds(F,t), added/2, deleted/2, used/1, altok(A,I,t) (member I of A's
%         group can run), parallel.

#defined first/2.  #defined next/3.  #defined last/2.  #defined chained/1.
#defined reads/3.  #defined readslast/2.
#defined merged/1.  #defined opre/2.  #defined alts/1.  #defined alt1/2.  #defined altn/2.
#defined altpre/3.  #defined altnot/2.

parallel.  % for groups_show.lp

#program step(t).

{ occurs(A,t) : candidate(A), not merged(A) }.

val(F,A,t) :- first(F,A), holds(F,t-1).
val(F,B,t) :- next(F,A,B), occurs(A,t), add(A,F).
val(F,B,t) :- next(F,A,B), val(F,A,t), not del(A,F).
val(F,B,t) :- next(F,A,B), val(F,A,t), del(A,F), not occurs(A,t).

holds(F,t) :- last(F,A), occurs(A,t), add(A,F).
holds(F,t) :- last(F,A), val(F,A,t), not del(A,F).
holds(F,t) :- last(F,A), val(F,A,t), del(A,F), not occurs(A,t).
holds(F,t) :- holds(F,t-1), not chained(F).

val(F,R,t) :- reads(F,R,B), val(F,B,t).
val(F,R,t) :- readslast(F,R), holds(F,t).

:- occurs(A,t), pre(A,F),  not opre(A,F), not val(F,A,t).
:- occurs(A,t), npre(A,F), val(F,A,t).

% A group's representative A runs if the rest of some member's preconditions
% holds where A runs: one fluent F (alt1) or several (altn: altok).
altok(A,I,t) :- occurs(A,t), altn(A,I), val(F,A,t) : altpre(A,I,F).
:- occurs(A,t), alts(A), not val(F,A,t) : alt1(A,F); not altok(A,I,t) : altn(A,I).
% An implied group (an exact invariant decides): none of altnot(A,_) holds there.
:- occurs(A,t), altnot(A,F), val(F,A,t).

added(F,t)   :- occurs(A,t), add(A,F).
deleted(F,t) :- occurs(A,t), del(A,F).
used(t) :- occurs(_,t).

% Steps beyond the horizon being solved are switched off by the driver when it
% solves a smaller horizon than the grounded one (false by default, incmode).
#external inactive(t).
:- used(t), inactive(t).

% Empty steps only at the end (sound symmetry breaking, as in transition.lp).
:- used(t), t > 1, not used(t-1).

#minimize { C,A,t : occurs(A,t), cost(A,C) }.

#show occurs/2.
