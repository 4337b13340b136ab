% transition.lp -- program part `step(t)`: the state transition from t-1 to t.
%
% Used by mode O with sequential.lp, which decides which actions occur (mode S's
% exists_step.lp has its own transition rules).
% Reads:  occurs(A,t) (chosen there), pre/2, npre/2, add/2, del/2, cost/2, holds/2, and
%         the groups of interchangeable actions (opre/2, alts/1, alt1/2, altn/2,
%         altpre/3, altnot/2: vbp_asp/asp/groups.py; sequential.lp chooses
%         representatives only).
%         del(A,F) is the *effective* delete: the compiler omits deletes that the
%         same instance also adds (PDDL: add wins), so add/2 and del/2 are disjoint.
% Writes:
%   holds(F,t)    fluent F is true after step t (only reachable fluents occur)
%   deleted(F,t)  some action occurring at step t deletes F
%   added(F,t)    some action occurring at step t adds F
%   used(t)       some action occurs at step t (forbidden if the external
%                 inactive(t) is true)
%   altok(A,I,t)  member I of representative A's group can run at step t
% Minimizes the summed cost of all occurring actions (zero-cost actions add nothing).

% derived(F) (adl.lp): a derived atom is not inertial; the literal vanishes in grounding
% for a STRIPS task.
#defined derived/1.
#defined opre/2.  #defined alts/1.  #defined alt1/2.  #defined altn/2.  #defined altpre/3.
#defined altnot/2.

#program step(t).

:- occurs(A,t), pre(A,F),  not opre(A,F), not holds(F,t-1).
:- occurs(A,t), npre(A,F), holds(F,t-1).

% A group's representative A runs if the rest of some member's preconditions
% holds before the step: one fluent F (alt1) or several (altn: altok).
altok(A,I,t) :- occurs(A,t), altn(A,I), holds(F,t-1) : altpre(A,I,F).
:- occurs(A,t), alts(A), not holds(F,t-1) : alt1(A,F); not altok(A,I,t) : altn(A,I).
% An implied group (an exact invariant decides): none of altnot(A,_) holds before.
:- occurs(A,t), altnot(A,F), holds(F,t-1).

added(F,t)   :- occurs(A,t), add(A,F).
deleted(F,t) :- occurs(A,t), del(A,F).

holds(F,t) :- added(F,t).
holds(F,t) :- holds(F,t-1), not deleted(F,t), not derived(F).

used(t) :- occurs(_,t).

% Steps beyond the horizon being solved are switched off by the driver when it
% solves a smaller horizon than the grounded one (false by default, incmode).
#external inactive(t).
:- used(t), inactive(t).

% Empty steps only at the end of a plan (if step t-1 is empty, so is step t).
% Sound symmetry breaking: dropping empty steps never changes a plan, and with it
% horizon h covers exactly the plans of at most h steps.
:- used(t), t > 1, not used(t-1).

#minimize { C,A,t : occurs(A,t), cost(A,C) }.

#show occurs/2.
