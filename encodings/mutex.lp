% mutex.lp -- program part `step(t)`: verified mutex invariants as redundant constraints.
%
% mutex(G,F): fluent F belongs to ground mutex group G, facts added by the driver
% from vbp_asp.invariants (each group is proven by induction to hold at most one
% true atom in every reachable state, e.g. a package is at one place or in one
% truck). Implied by the initial state and the actions, the constraint lets the
% solver reason backwards from the goal without impossible intermediate states.
% mutex_exact(G): exactly one atom of G holds in every reachable state.
% Measured on the 97 STRIPS IPC instances (one view; BENCHMARKS.md, "What each
% redundant encoding buys"): mode S, 20 s, solves 91 with it and 86 without (2.7x
% the conflicts on the 86); mode O with clingo alone, 10 s, proves 51 and 45.
% Reads:  mutex/2, mutex_exact/1, holds/2.
% Writes: nothing.

#defined mutex/2.  #defined mutex_exact/1.

#program step(t).

:- mutex(G,_), 2 #count { F : mutex(G,F), holds(F,t) }.
:- mutex_exact(G), #count { F : mutex(G,F), holds(F,t) } = 0.
