% groups_show.lp -- program part `step(t)` for the clingo pipeline (vbp-asp compile):
% which member of a group of interchangeable actions a chosen representative is.
%
% The solving encodings choose a group's representative A only (exists_step.lp,
% sequential.lp with transition.lp); A runs as any member I (member(A,I,B), I = 1..n
% in aid order) whose own preconditions altpre(A,I,F) hold where A runs. This part
% picks the first such member and shows picked(A,B,t), which `vbp-asp decode` puts
% in A's place. The driver picks the same member in Python
% (vbp_asp/asp/session.py), without these rules, which are per member and step.
% Reads:  member/3, altpre/3, occurs/2, and where A runs: val/3 in mode S (with
%         exists_step.lp's fact parallel), holds/2 before the step in mode O.
% Writes: fits(A,I,t) (member I can run), earlier(A,I,t) (one before I can),
%         picked(A,B,t) (shown).

#defined member/3.  #defined altpre/3.  #defined val/3.  #defined parallel/0.

#program step(t).

fits(A,I,t) :- parallel, occurs(A,t), member(A,I,_), val(F,A,t) : altpre(A,I,F).
fits(A,I,t) :- not parallel, occurs(A,t), member(A,I,_), holds(F,t-1) : altpre(A,I,F).
earlier(A,I,t) :- member(A,I,_), fits(A,I-1,t).
earlier(A,I,t) :- member(A,I,_), earlier(A,I-1,t).
picked(A,B,t)  :- fits(A,I,t), member(A,I,B), not earlier(A,I,t).

#show picked/3.
