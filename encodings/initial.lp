% initial.lp -- program part `base`: the initial state is the state at step 0.
%
% Every planning mode loads it; the goal agenda's session loads chunk.lp instead.
% Reads:  init/1.
% Writes: holds(F,0).

holds(F,0) :- init(F).
