% goal_count.lp -- program part `check(t)`: a goal-counting bound (redundant, sound).
%
% One action makes at most `gain` unsatisfied goal literals true (the most goal
% atoms it adds plus negative-goal atoms it deletes, over all candidate actions;
% sequential plans, one action per step). So at step s of a plan with horizon t
% at most (t-s)*gain goal literals may still be unsatisfied. With several actions
% per step the bound would not hold; this file is only loaded with sequential.lp.
% Measured (97 STRIPS IPC instances, mode O with clingo alone, 10 s): 51 proven
% with it, 48 without.
% Reads:  query/1, goal/1, ngoal/1, holds/2, candidate/1, add/2, del/2.
% Writes: gain(A,N) (goal literals A can satisfy), gain(N) (their maximum).

#program base.

gain(A,N) :- candidate(A), N = #count { F : add(A,F), goal(F) ; F : del(A,F), ngoal(F) }.
gain(M)   :- M = #max { N,A : gain(A,N) }, M > 0.

#program check(t).

:- query(t), gain(K), S = 0..t-1,
   #count { F : goal(F), not holds(F,S) ; F : ngoal(F), holds(F,S) } > (t-S)*K.
