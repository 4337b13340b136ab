% effective.lp -- program part `step(t)`: every occurring action changes something
% that matters (redundant for the semantics, sound for optimal plans).
%
% An action is effective at step t if it adds a fluent false at t-1, or deletes a
% fluent true at t-1 that is negatively relevant (relevance.lp). Removing an
% ineffective action from a plan (sequential or forall-step) leaves a valid plan
% with the same fluents negatively relevant and a superset of the others, at no
% higher cost; so some optimal plan has only effective actions.
% Reads:  occurs/2, add/2, del/2, holds/2, relneg/1.
% Writes: effective(A,t).

#program step(t).

effective(A,t) :- occurs(A,t), add(A,F), not holds(F,t-1).
effective(A,t) :- occurs(A,t), del(A,F), holds(F,t-1), relneg(F).
:- occurs(A,t), not effective(A,t).
