% reachability.lp -- program part `base`: delete-relaxed reachability.
%
% Reads:  (facts and schema rules written by vbp_asp/compiler.py)
%   init(F)    fluent atom F is true in the initial state
%   poss(A)    action instance A is delete-relaxed reachable (one rule per schema)
%   reach(F)   per add effect of a schema: reach(F) :- poss(A) (the compiler writes
%              these from the schema, so add/2 need only hold the candidates')
% Writes:
%   reach(F)   F is true in some delete-relaxed reachable state; the schema rules
%              for poss/1 read it, so the grounder computes the relaxed fixpoint
%              (positive and stratified) and grounds only reachable actions
% (The state at step 0 is initial.lp's, or chunk.lp's for the goal agenda.)
% Declares every predicate the compiler may leave without rules, so that tasks
% without e.g. negative preconditions or function values ground without warnings.

#defined init/1.   #defined static/1.  #defined type/2.   #defined fvalue/2.
#defined goal/1.   #defined ngoal/1.   #defined poss/1.   #defined pre/2.
#defined npre/2.   #defined add/2.     #defined del/2.    #defined cost/2.
#defined inactive/1.

reach(F) :- init(F).
