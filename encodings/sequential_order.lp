% sequential_order.lp -- program part `step(t)` for mode O: canonical order of
% independent neighbours (symmetry breaking, sound).
%
% Two consecutive actions A (step t-1) and B (step t) are independent when
% neither changes (adds or deletes) a fluent the other one mentions in a
% precondition and they change no common fluent: then B,A is executable too and
% reaches the same state at the same cost. Among all plans that differ only by
% such swaps the one that is smallest in the action order aid/2 has no
% independent pair with aid(B) < aid(A), so forbidding that pattern loses no plan
% cost. The encoding is linear: per step one #sum over the action ids.
% Reads:  occurs/2, pre/2, npre/2, added/2, deleted/2, used/1, aid(A,I) (a distinct
%         positive integer per reachable action, added by the driver / compiler).
% Writes: changed(F,t), mentions(F,t), depends(t) (B at t is not independent of
%         the action at t-1).

#program step(t).

changed(F,t)  :- added(F,t).
changed(F,t)  :- deleted(F,t).
mentions(F,t) :- occurs(A,t), pre(A,F).
mentions(F,t) :- occurs(A,t), npre(A,F).

depends(t) :- t > 1, changed(F,t-1), mentions(F,t).
depends(t) :- t > 1, mentions(F,t-1), changed(F,t).
depends(t) :- t > 1, changed(F,t-1), changed(F,t).

:- used(t), t > 1, not depends(t),
   #sum { I,A,1 : occurs(A,t-1), aid(A,I) ; -I,B,2 : occurs(B,t), aid(B,I) } > 0.
