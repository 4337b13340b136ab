% nogoods.lp -- programs `step(t)` and `check(t)`: abstract plans a view may not repeat.
%
% When a later view finds no plan under the restriction MODIFY derived from this
% view's plan, the planner goes back and forbids that plan: nogood N lists the
% action instances that were pinned (nogood(N,A)). A plan that uses only actions
% of nogood N would give the later view the same pins or fewer, so it would fail
% there too; every plan must therefore escape each nogood with at least one
% action outside it.
%
% Reads:  nogood_id(N), nogood(N,A) (facts added by the driver), occurs(A,t),
%         query(t).
% Writes: escaped(N,t): some action outside nogood N occurs at a step <= t.

#program step(t).

escaped(N,t) :- nogood_id(N), occurs(A,t), not nogood(N,A).
escaped(N,t) :- nogood_id(N), escaped(N,t-1).

#program check(t).

:- query(t), nogood_id(N), not escaped(N,t).
