% sequential.lp -- program part `step(t)` for mode O: one action per step.
%
% Reads:  poss(A) (reachable action instances).
% Writes: occurs(A,t), at most one per step; with transition.lp's rule that empty
%         steps come last, horizon h holds every sequential plan of length <= h.

#program step(t).

{ occurs(A,t) : poss(A) } 1.
