% adl.lp -- programs `base` and `step(t)`: conditional effects and derived predicates.
%
% Loaded with the STRIPS encodings for a task outside STRIPS (vbp_asp/asp/adl_rules.py
% writes the facts' rules): it extends the relaxation, the relevance and the state.
% Reads:  ceff(A,E) (conditional effect E of action A, relaxed-reachable), ccond/cncond(E,F)
%         (its fluent conditions), cadd/cdel(E,F) (its effects); dax(X) (a relaxed-reachable
%         axiom instance), dhead(X,D), dbody/dnbody(X,F) (its fluent body literals, a
%         forall's over every object), ddead(X) (a static part of its body fails).
% Writes: reach/1 and candidate/1, relpos/1, relneg/1 (as reachability.lp and relevance.lp),
%         derived(D) (D is a derived atom: not inertial, never chained), holds(D,t) (the
%         least model of the rules over the state at t: with stratified negation, as PDDL's
%         semantics of derived predicates).

#defined ceff/2.  #defined ccond/2.  #defined cncond/2.  #defined cadd/2.  #defined cdel/2.
#defined cfree/1. #defined dax/1.    #defined dhead/2.   #defined dbody/2. #defined dnbody/2.
#defined ddead/1.

reach(F) :- ceff(A,E), cadd(E,F).
reach(D) :- dhead(X,D), not ddead(X).
derived(D) :- dhead(X,D), not ddead(X).

% Relevance (relevance.lp's argument holds): an effect that changes a relevant fluent in
% either direction makes its condition relevant both ways (the pruned plan must fire the
% same effects); a derived atom passes its relevance on to its body, negation flipping it.
candidate(A) :- ceff(A,E), cadd(E,F), relpos(F).
candidate(A) :- ceff(A,E), cdel(E,F), relneg(F).
crelevant(E) :- candidate(A), ceff(A,E), cadd(E,F), relpos(F).
crelevant(E) :- candidate(A), ceff(A,E), cadd(E,F), relneg(F).
crelevant(E) :- candidate(A), ceff(A,E), cdel(E,F), relpos(F).
crelevant(E) :- candidate(A), ceff(A,E), cdel(E,F), relneg(F).
relpos(F) :- crelevant(E), ccond(E,F).   relneg(F) :- crelevant(E), ccond(E,F).
relpos(F) :- crelevant(E), cncond(E,F).  relneg(F) :- crelevant(E), cncond(E,F).
relpos(F) :- relpos(D), dhead(X,D), dbody(X,F).   relneg(F) :- relpos(D), dhead(X,D), dnbody(X,F).
relneg(F) :- relneg(D), dhead(X,D), dbody(X,F).   relpos(F) :- relneg(D), dhead(X,D), dnbody(X,F).

holds(D,0) :- dhead(X,D), not ddead(X),
              holds(F,0) : dbody(X,F); not holds(F,0) : dnbody(X,F).

#program step(t).

holds(D,t) :- dhead(X,D), not ddead(X),
              holds(F,t) : dbody(X,F); not holds(F,t) : dnbody(X,F).
