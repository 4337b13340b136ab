% landmarks.lp -- mode O: disjunctive action landmarks as redundant constraints.
%
% lmcut(I), lm(I,A): cut I of the LM-cut lower bound, action A belongs to it
% (facts added by the driver / compiler after grounding base): every plan (made of candidate
% actions) contains an action of every cut. lm_disjoint: no action is in two
% cuts (always so with uniform costs), so one step hits at most one cut and at
% step S of a plan with horizon t at most t-S cuts can still be unhit.
% Measured (97 STRIPS IPC instances, mode O with clingo alone, 10 s): 51 proven
% with it, 50 without; a small gain, kept.
% Reads:  lmcut/1, lm/2, lm_disjoint/0, occurs/2, query/1.
% Writes: lmhit(I,t) (an action of cut I occurs at t), lmby(I,t) (cut I
%         was hit at some step <= t).

#defined lmcut/1.  #defined lm/2.  #defined lm_disjoint/0.

#program step(t).
lmhit(I,t) :- occurs(A,t), lm(I,A).
lmby(I,t)  :- lmhit(I,t).
lmby(I,t)  :- lmby(I,t-1).

#program check(t).
:- query(t), lmcut(I), not lmby(I,t).
:- query(t), lm_disjoint, S = 0..t-1, #count { I : lmcut(I), not lmby(I,S) } > t-S.
