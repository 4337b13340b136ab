% zero_relaxed.lp -- mode O with zero-cost actions: a relaxation that bounds cost.
%
% With zero-cost actions no step bound follows from the costs, so the sequential
% encoding alone cannot prove optimality. This program counts only the
% positive-cost actions: horizon t allows t of them (empty steps at the end), and
% before each one, and after the last, a run of zero-cost actions is relaxed: from
% state S, zr(F,t) holds for what zero-cost actions can reach ignoring deletes and
% negative preconditions, and the state zh(.,t) after the run may hold any of it,
% and may drop an atom of S only if a reachable zero-cost action deletes it. Every
% real plan maps to a model with the same positive-cost actions (each zero-cost
% action of a run is relaxed-reachable from the run's first state), and the
% verified mutex groups hold in all these states. So "no model with cost <= U-1
% within floor((U-1)/c) steps" (c: cheapest positive cost) proves that no plan is
% cheaper than U. Its models are not plans; the driver uses it for proofs only.
% Load instead of transition.lp/sequential.lp, with reachability.lp, relevance.lp,
% mutex.lp (whose constraint on holds/2 still applies: those are real states).
% Reads:  candidate/1, pre/2,
%         npre/2, add/2, del/2, cost/2, goal/1, ngoal/1, mutex/2, mutex_exact/1,
%         holds/2.
% Writes: zero(A) (the zero-cost candidates), zr(F,t), zposs(A,t), zdel(F,t), zh(F,t) (the state after the zero-cost run
%         of layer t), occurs(A,t) (positive-cost actions), holds(F,t) (the state
%         after it), added/2, deleted/2, used/1.

zero(A) :- candidate(A), cost(A,0).

zr(F,0)    :- holds(F,0).
zposs(A,0) :- zero(A), candidate(A), zr(F,0) : pre(A,F).
zr(F,0)    :- zposs(A,0), add(A,F).
zdel(F,0)  :- zposs(A,0), del(A,F).
{ zh(F,0) } :- zr(F,0).
:- holds(F,0), not zh(F,0), not zdel(F,0).

#program step(t).

% (The mutex facts come after base is grounded: constrain zh(.,0) here.)
:- t = 1, mutex(G,_), 2 #count { F : mutex(G,F), zh(F,0) }.
:- t = 1, mutex_exact(G), #count { F : mutex(G,F), zh(F,0) } = 0.

{ occurs(A,t) : candidate(A), not zero(A) } 1.
:- occurs(A,t), pre(A,F),  not zh(F,t-1).
:- occurs(A,t), npre(A,F), zh(F,t-1).
added(F,t)   :- occurs(A,t), add(A,F).
deleted(F,t) :- occurs(A,t), del(A,F).
holds(F,t) :- added(F,t).
holds(F,t) :- zh(F,t-1), not deleted(F,t).
used(t) :- occurs(_,t).
:- used(t), t > 1, not used(t-1).

zr(F,t)    :- holds(F,t).
zposs(A,t) :- zero(A), candidate(A), zr(F,t) : pre(A,F).
zr(F,t)    :- zposs(A,t), add(A,F).
zdel(F,t)  :- zposs(A,t), del(A,F).
{ zh(F,t) } :- zr(F,t).
:- holds(F,t), not zh(F,t), not zdel(F,t).
:- mutex(G,_), 2 #count { F : mutex(G,F), zh(F,t) }.
:- mutex_exact(G), #count { F : mutex(G,F), zh(F,t) } = 0.

#external inactive(t).
:- used(t), inactive(t).

#minimize { C,A,t : occurs(A,t), cost(A,C) }.

#program check(t).
#external query(t).

:- query(t), goal(F),  not zh(F,t).
:- query(t), ngoal(F), zh(F,t).
