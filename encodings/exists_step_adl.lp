% exists_step_adl.lp -- program part `step(t)` for mode S on a task outside STRIPS.
%
% exists_step.lp's relaxed exists-step plans (read it first), with conditional effects
% and derived predicates; it replaces exists_step.lp. The semantics it guarantees: the
% actions of a step, run one after the other in aid order, form a valid sequential plan.
% - A conditional effect of A reads its condition where A runs: a chained basic fluent
%   through val(F,A,t), so A is in the chain of every fluent its conditions and effects
%   mention (the driver's first/next/last facts); the effects that fire there (padd,
%   pdel) move the chain on. An atom both added and deleted by A holds after A.
% - A derived atom is not chained: an action that reads one (precondition or condition)
%   sees its value at the start of the step. That is its value where the action runs if
%   every basic fluent its rules depend on (transitively; dsupp(A,F), from the driver, for
%   the fluents some action changes) has its start value there, so A is in the chain of
%   each such F and must see it unchanged. Derived atoms at the end of a step follow from
%   its state (adl.lp).
% Reads:  candidate/1, pre/2, npre/2, add/2, del/2, cost/2, ceff/2, ccond/2, cncond/2,
%         cadd/2, cdel/2, cfree/1, derived/1, first/2, next/3, last/2, chained/1,
%         dsupp/2, holds/2.
% Writes: occurs/2, val/3, fires/2, padd/3, pdel/3, holds/2, added/2, deleted/2, used/1.

#defined first/2.  #defined next/3.  #defined last/2.  #defined chained/1.
#defined dsupp/2.

#program step(t).

{ occurs(A,t) : candidate(A) }.

% The value of condition F where A runs in step t: true (at/3) or false (nat/3); a
% basic fluent is chained, a derived atom has its value at the start of the step.
at(E,F,t)  :- occurs(A,t), ceff(A,E), ccond(E,F), chained(F), val(F,A,t).
at(E,F,t)  :- occurs(A,t), ceff(A,E), ccond(E,F), derived(F), holds(F,t-1).
nat(E,F,t) :- occurs(A,t), ceff(A,E), cncond(E,F), chained(F), not val(F,A,t).
nat(E,F,t) :- occurs(A,t), ceff(A,E), cncond(E,F), derived(F), not holds(F,t-1).
fires(E,t) :- occurs(A,t), ceff(A,E), not cfree(E),
              at(E,F,t) : ccond(E,F); nat(E,F,t) : cncond(E,F).
{ fires(E,t) } :- occurs(A,t), ceff(A,E), cfree(E),
                  at(E,F,t) : ccond(E,F); nat(E,F,t) : cncond(E,F).

padd(F,A,t) :- occurs(A,t), add(A,F).
padd(F,A,t) :- fires(E,t), ceff(A,E), cadd(E,F).
pdel(F,A,t) :- occurs(A,t), del(A,F), not padd(F,A,t).
pdel(F,A,t) :- fires(E,t), ceff(A,E), cdel(E,F), not padd(F,A,t).

val(F,A,t) :- first(F,A), holds(F,t-1).
val(F,B,t) :- next(F,A,B), padd(F,A,t).
val(F,B,t) :- next(F,A,B), val(F,A,t), not pdel(F,A,t).

holds(F,t) :- last(F,A), padd(F,A,t).
holds(F,t) :- last(F,A), val(F,A,t), not pdel(F,A,t).
holds(F,t) :- holds(F,t-1), not chained(F), not derived(F).

:- occurs(A,t), pre(A,F),  chained(F), not val(F,A,t).
:- occurs(A,t), npre(A,F), chained(F), val(F,A,t).
:- occurs(A,t), pre(A,F),  derived(F), not holds(F,t-1).
:- occurs(A,t), npre(A,F), derived(F), holds(F,t-1).

:- occurs(A,t), dsupp(A,F), val(F,A,t), not holds(F,t-1).
:- occurs(A,t), dsupp(A,F), not val(F,A,t), holds(F,t-1).

added(F,t)   :- padd(F,A,t).
deleted(F,t) :- pdel(F,A,t).
used(t) :- occurs(_,t).

#external inactive(t).
:- used(t), inactive(t).

% Empty steps only at the end (sound symmetry breaking, as in exists_step.lp).
:- used(t), t > 1, not used(t-1).

#minimize { C,A,t : occurs(A,t), cost(A,C) }.

#show occurs/2.
