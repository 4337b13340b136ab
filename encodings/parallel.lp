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
% (no constraint over pairs of actions); every rule joins one step atom with one
% static fact, which keeps multi-shot grounding fast.
% Reads:  candidate/1, pre/2, npre/2, add/2, del/2, added/2, deleted/2 (transition.lp).
% Writes: prekeep(A,F) / npreblock(A,F): A needs F and does not delete it / A needs F
%         false and does not add it; occurs(A,t) (any subset of the candidates);
%         needs(F,t), needskeep(F,t), nneeds(F,t), nneedsblock(F,t): some occurring
%         action has such a precondition on F; delocc/3, addocc/3: which occurring
%         action deletes / adds F; deleted2(F,t) / added2(F,t): at least two do.

#program base.

prekeep(A,F)   :- pre(A,F), not del(A,F).
npreblock(A,F) :- npre(A,F), not add(A,F).

#program step(t).

{ occurs(A,t) : candidate(A) }.

needs(F,t)       :- occurs(A,t), pre(A,F).
needskeep(F,t)   :- occurs(A,t), prekeep(A,F).
nneeds(F,t)      :- occurs(A,t), npre(A,F).
nneedsblock(F,t) :- occurs(A,t), npreblock(A,F).
delocc(A,F,t)    :- occurs(A,t), del(A,F).
addocc(A,F,t)    :- occurs(A,t), add(A,F).
deleted2(F,t)    :- deleted(F,t), 2 #count { A : delocc(A,F,t) }.
added2(F,t)      :- added(F,t), 2 #count { A : addocc(A,F,t) }.

% (1): a needer that does not delete F conflicts with any deleter (a different
%      action); a needer that deletes F itself conflicts with a second deleter.
:- deleted(F,t), needskeep(F,t).
:- deleted2(F,t), needs(F,t).
% (2): the same for adders and negative preconditions.
:- added(F,t), nneedsblock(F,t).
:- added2(F,t), nneeds(F,t).
% (3): adds and deletes of F come from different actions (they are disjoint).
:- added(F,t), deleted(F,t).
