% chunk_landmark.lp -- with chunk.lp, the goal agenda's chunks toward a landmark
% (vbp_asp/task/landmarks.py, vbp_asp/solver/agenda.py): a fluent that is no goal
% may be wanted at the chunk's end too. A session of its own, made only where a goal
% is too far for one chunk, so that the goal chunks' program stays as it is (the
% externals of every reachable fluent changed clasp's search there: generated
% blocksworld-30-1 126 -> 166 steps, -40-2 not solved in 30 s).
% Reads:  reach/1, goal/1.

#external wanted(F) : reach(F), not goal(F).
