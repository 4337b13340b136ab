% sequential.lp -- program part `step(t)` for mode O: one action per step.
%
% Reads:  candidate(A) (reachable and relevant action instances, relevance.lp),
%         merged(B) (a member of a group of interchangeable actions that only its
%         representative stands for: vbp_asp/asp/groups.py).
% Writes: occurs(A,t), at most one per step; with transition.lp's rule that empty
%         steps come last, horizon h holds every sequential plan of length <= h.

#defined merged/1.

#program step(t).

{ occurs(A,t) : candidate(A), not merged(A) } 1.
