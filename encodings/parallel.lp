% parallel.lp -- program part `step(t)` for mode S: forall-step parallel plans.
%
% A set of actions may occur in the same step only if every serialisation of it
% is executable and reaches the same state (forall-step semantics), so any order
% within a step is a valid sequential plan. With effective deletes (add/2 and
% del/2 disjoint per action) that holds iff no occurring action
%   (1) deletes a fluent another occurring action needs (pre),
%   (2) adds a fluent another occurring action needs false (npre),
%   (3) adds a fluent another occurring action deletes.
% Each condition is encoded per fluent, linear in the size of pre/npre/add/del
% (no constraint over pairs of actions).
% Reads:  poss/1, pre/2, npre/2, add/2, del/2, added/2, deleted/2 (transition.lp).
% Writes: occurs(A,t) (any subset of reachable actions), deleted2(F,t) / added2(F,t):
%         at least two occurring actions delete / add F.

#program step(t).

{ occurs(A,t) : candidate(A) }.

deleted2(F,t) :- 2 #count { A : occurs(A,t), del(A,F) }, deleted(F,t).
added2(F,t)   :- 2 #count { A : occurs(A,t), add(A,F) }, added(F,t).

% (1): a needer that does not delete F itself conflicts with any deleter;
%      a needer that deletes F conflicts with a second deleter.
:- deleted(F,t),  occurs(B,t), pre(B,F), not del(B,F).
:- deleted2(F,t), occurs(B,t), pre(B,F).
% (2): symmetric, for adders and negative preconditions.
:- added(F,t),  occurs(B,t), npre(B,F), not add(B,F).
:- added2(F,t), occurs(B,t), npre(B,F).
% (3): adds and deletes of F are made by different actions (they are disjoint).
:- added(F,t), deleted(F,t).
