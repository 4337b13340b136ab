% conditional.lp -- program part `step(t)` for mode O: conditional effects take place.
%
% Added to transition.lp (sequential plans) for a task with conditional effects: the
% conditions are read in the state before the step, as the precondition is; an atom
% both added and deleted holds afterwards (transition.lp's holds/2 rules), as in PDDL.
% An effect whose condition FILTER cut (cfree/1) may or may not take place: a choice,
% so that the view is a relaxation of the task.
% Reads:  occurs/2, ceff/2, ccond/2, cncond/2, cadd/2, cdel/2, cfree/1, holds/2.
% Writes: fires(E,t) (effect E takes place at step t), added/2, deleted/2.

#program step(t).

fires(E,t) :- occurs(A,t), ceff(A,E), not cfree(E),
              holds(F,t-1) : ccond(E,F); not holds(F,t-1) : cncond(E,F).
{ fires(E,t) } :- occurs(A,t), ceff(A,E), cfree(E),
              holds(F,t-1) : ccond(E,F); not holds(F,t-1) : cncond(E,F).
added(F,t)   :- fires(E,t), cadd(E,F).
deleted(F,t) :- fires(E,t), cdel(E,F).
