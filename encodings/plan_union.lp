% plan_union.lp -- program part `union`: find a plan that uses an action not seen yet.
%
% Added to a session of mode S (exists_step.lp) and grounded once after the
% steps of the horizon. The driver asks for models within a cost bound
% (clasp's --opt-mode=enum,<bound>); after each model it marks the model's
% actions seen(A), so the next model must use an action no earlier model used.
% When no model is left, the actions seen are exactly those that occur in some
% plan of at most the horizon's steps and cost <= the bound (clingo's brave
% consequences, projected onto the actions).
% Reads:  candidate/1 (relevance.lp), occurs/2.
% Writes: in_plan(A), fresh; the externals seen(A) (false until the driver sets them).

#program union.

#external seen(A) : candidate(A).
in_plan(A) :- occurs(A,T).
fresh :- in_plan(A), not seen(A).
:- not fresh.
