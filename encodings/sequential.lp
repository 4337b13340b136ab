% sequential.lp -- program part `step(t)` for mode O: one action per step.
%
% Reads:  candidate(A) (reachable and relevant action instances, relevance.lp).
% Writes: occurs(A,t), at most one per step; with transition.lp's rule that empty
%         steps come last, horizon h holds every sequential plan of length <= h.

#program step(t).

{ occurs(A,t) : candidate(A) } 1.
