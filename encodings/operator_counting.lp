% operator_counting.lp -- a lower bound on the cost of every plan, as an integer program
% (vbp_asp/asp/counting.py builds the facts and reads the bound).
%
% The unknowns are how often each action class occurs in a plan, n(A,1..M) in unary,
% and how many of those occurrences change a fluent they may leave unchanged,
% m(A,F,D,1..M). Every plan's counts meet the state equation (a fluent's net
% change over the plan is what its first and last values allow), hit every LM-cut
% landmark, and add every precondition that is false initially, so the least cost
% of counts that do bounds every plan's cost from below.
% Reads:  act(A,C,M)    action class A costs C and occurs at most M times in a plan
%                       of cost <= the budget;
%         always(A,F,D) every occurrence of A changes fluent F by D (1 or -1);
%         maybe(A,F,D)  an occurrence of A changes F by D or leaves it;
%         change(F,Lo,Hi) F's net change over a plan lies in Lo..Hi;
%         lm(I,A)       landmark I (an LM-cut cut) holds class A;
%         needs(A,F)    A requires F, which is false initially;
%         budget(B)     only counts of cost <= B (counts beyond cannot matter).
% Writes: n(A,K)        class A occurs at least K times;
%         m(A,F,D,K)    at least K of them change F by D (a maybe effect).

#defined maybe/3.  #defined lm/2.  #defined needs/2.

{ n(A,1..M) } :- act(A,_,M).
n(A,K) :- n(A,K+1), K > 0.
{ m(A,F,D,1..M) } :- maybe(A,F,D), act(A,_,M).
m(A,F,D,K) :- m(A,F,D,K+1), K > 0.
:- m(A,F,D,K), not n(A,K).

:- change(F,Lo,_), #sum { D,A,K : n(A,K), always(A,F,D); D,A,K : m(A,F,D,K) } < Lo.
:- change(F,_,Hi), #sum { D,A,K : n(A,K), always(A,F,D); D,A,K : m(A,F,D,K) } > Hi.
:- lm(I,_), not n(A,1) : lm(I,A).
% A precondition false initially is added by an occurrence that changes it (before
% the action; the order is not stated, so two actions may support each other).
added(F) :- always(A,F,1), n(A,1).
added(F) :- m(A,F,1,1).
:- needs(A,F), n(A,1), not added(F).
:- budget(B), #sum { C,A,K : n(A,K), act(A,C,_) } > B.

#minimize { C,A,K : n(A,K), act(A,C,_) }.
