% relevance.lp -- program part `base`: backward relevance (sound pruning).
%
% A fluent is relevant positively if it is a goal or a precondition of a relevant
% action, negatively if it is a negative goal or negative precondition of one; an
% action is relevant if it adds a positively relevant or (effectively) deletes a
% negatively relevant fluent. Dropping every irrelevant action from a plan leaves
% a plan (states only gain fluents outside the negatively relevant ones) of no
% higher cost, so only relevant actions are candidates.
% Reads:  poss/1, add/2, del/2, goal/1, ngoal/1, and pre/2, npre/2 (which the
%         compiler derives for candidates only).
% Writes: candidate(A) (the actions the step programs choose from),
%         relpos(F), relneg(F).

relpos(F) :- goal(F).
relneg(F) :- ngoal(F).
candidate(A) :- poss(A), add(A,F), relpos(F).
candidate(A) :- poss(A), del(A,F), relneg(F).
relpos(F) :- candidate(A), pre(A,F).
relneg(F) :- candidate(A), npre(A,F).
