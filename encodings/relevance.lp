% relevance.lp -- program part `base`: backward relevance (sound pruning).
%
% A fluent is relevant positively if it is a goal or a precondition of a relevant
% action, negatively if it is a negative goal or negative precondition of one; an
% action is relevant if it adds a positively relevant or (effectively) deletes a
% negatively relevant fluent. Dropping every irrelevant action from a plan leaves
% a plan (states only gain fluents outside the negatively relevant ones) of no
% higher cost, so only relevant actions are candidates.
% The compiler writes the action rules per schema effect, from poss/1:
%   candidate(A) :- poss(A), relpos(F).   (A adds F)
%   candidate(A) :- poss(A), relneg(F).   (A effectively deletes F)
% Reads:  goal/1, ngoal/1, and pre/2, npre/2 (which the compiler derives for
%         candidates only, as add/2, del/2 and cost/2).
% Writes: relpos(F), relneg(F); with the compiler's rules candidate(A) (the
%         actions the step programs choose from).

relpos(F) :- goal(F).
relneg(F) :- ngoal(F).
relpos(F) :- candidate(A), pre(A,F).
relneg(F) :- candidate(A), npre(A,F).
