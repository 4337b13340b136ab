% chunk.lp -- the goal agenda's session (vbp_asp/solver/agenda.py), instead of
% initial.lp and goal.lp: one grounding serves every chunk of the agenda.
%
% A chunk starts in a state the earlier chunks reached (reachable from the initial
% state, so the candidates grounded from it cover its successors) and must reach
% a part of the task's goal: the driver switches start(F) on for the fluents of
% that state and wanted(F) / unwanted(F) for the goal literals of the chunk
% (chunk_landmark.lp: any fluent wanted, for a chunk toward a landmark).
% Actions that lead to a dead end from any state (forbidden(A), facts the driver
% adds before the steps are grounded) never occur.
% Reads:  reach/1, goal/1, ngoal/1, forbidden/1, occurs/2.
% Writes: holds(F,0), the external query(t) (check(t): one horizon at a time).

#defined forbidden/1.

#external start(F) : reach(F).
#external wanted(F) : goal(F).
#external unwanted(F) : ngoal(F).

holds(F,0) :- start(F).

#program step(t).

:- occurs(A,t), forbidden(A).

#program check(t).
#external query(t).

:- query(t), wanted(F), not holds(F,t).
:- query(t), unwanted(F), holds(F,t).
