% goal.lp -- program part `check(t)`: the goal must hold at the horizon.
%
% Reads:  goal(F) / ngoal(F) (goal literals on fluents), holds/2.
% Writes: nothing; adds the external query(t), which the driver (or clingo's
%         incmode) sets true for the current horizon only.

#program check(t).
#external query(t).

:- query(t), goal(F),  not holds(F,t).
:- query(t), ngoal(F), holds(F,t).
