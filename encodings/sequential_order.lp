% sequential_order.lp -- mode O: canonical order of independent neighbours
% (symmetry breaking, sound), switched on by the driver when proofs get hard.
%
% Two consecutive actions A (step t-1) and B (step t) are independent when
% neither changes (adds or deletes) a fluent the other one mentions in a
% precondition and they change no common fluent: then B,A is executable too and
% reaches the same state at the same cost. Among the plans that differ only by
% such swaps the one smallest in the action order aid/2 has no independent pair
% with aid(B) < aid(A) (bubble sort), so forbidding that pattern loses no plan
% and no cost: each class of plans equal up to commuting actions keeps one member.
% Measured: refuting horizon 22 of kitchen goal 1+5's pinned last view takes 4.8 s
% with it and 32.6 s without (plain clingo on the exported program); on the 97
% STRIPS IPC instances (mode O with clingo alone, 10 s) 51 are proven with it and
% 49 without, at 1.5x the ground rules. It costs rules and propagation where the
% first plan is optimal, hence the external order_on, false until a refutation
% shot of the driver runs out of its slice.
% Reads:  occurs/2, pre/2, npre/2, altpre/3, altnot/2, added/2, deleted/2, used/1, aid(A,I) (distinct
%         positive integers per candidate action, from the driver), order_pairs (from
%         the driver for small tasks: one constraint per pair of actions, which
%         propagates better; otherwise one #sum per step, linear in the actions).
% Writes: changed(F,t), mentions(F,t), depends(t) (B at t is not independent of
%         the action at t-1), the external order_on.

#defined order_pairs/0.  #defined altpre/3.  #defined altnot/2.
#external order_on.

#program step(t).

changed(F,t)  :- added(F,t).
changed(F,t)  :- deleted(F,t).
mentions(F,t) :- occurs(A,t), pre(A,F).
mentions(F,t) :- occurs(A,t), npre(A,F).
mentions(F,t) :- occurs(A,t), altpre(A,_,F).  % any member of A's group (groups.py)
mentions(F,t) :- occurs(A,t), altnot(A,F).    % an implied group's excluded fluents

depends(t) :- t > 1, changed(F,t-1), mentions(F,t).
depends(t) :- t > 1, mentions(F,t-1), changed(F,t).
depends(t) :- t > 1, changed(F,t-1), changed(F,t).

:- order_on, order_pairs, t > 1, occurs(A,t-1), occurs(B,t), aid(A,I), aid(B,J), J < I,
   not depends(t).
:- order_on, not order_pairs, used(t), t > 1, not depends(t),
   #sum { I,A,1 : occurs(A,t-1), aid(A,I) ; -I,B,2 : occurs(B,t), aid(B,I) } > 0.
