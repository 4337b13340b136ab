% plan_union.lp -- program part `union`: find a plan that uses an action not seen yet.
%
% Added to a session of mode S (exists_step.lp) and grounded once after the
% steps of the horizon. The driver asks for models within a cost bound
% (clasp's --opt-mode=enum,<bound>); after each model it marks the model's
% actions seen(A), so the next model must use an action no earlier model used.
% When no model is left, the actions seen are exactly those that occur in some
% plan of at most the horizon's steps and cost <= the bound (clingo's brave
% consequences, projected onto the actions). A chosen representative of a group of
% interchangeable actions puts in the union every member whose preconditions hold
% where it runs: each gives a plan of its own. The representative of an implied group
% (no grouped/1: an invariant decides where some member can run) stands for itself
% here, and the driver puts all its members in the union (vbp_asp/asp/groups.py).
% Reads:  candidate/1 (relevance.lp), occurs/2, val/3, grouped/1, member/3, altpre/3.
% Writes: in_plan(A) (shown), fresh; the externals seen(A) (false until the driver
%         sets them).

#defined grouped/1.  #defined member/3.  #defined altpre/3.

#program union.

#external seen(A) : candidate(A).
in_plan(A) :- occurs(A,T), not grouped(A).
in_plan(B) :- occurs(A,T), member(A,I,B), val(F,A,T) : altpre(A,I,F).
fresh :- in_plan(A), not seen(A).
:- not fresh.

#show in_plan/1.
