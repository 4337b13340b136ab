"""asp: the task compiled to answer set programming, and the clingo session.

Takes: a :class:`~vbp_asp.task.model.Task` with MODIFY's pins, and the
encodings in ``encodings/``.
Gives: the compiled ``base`` program (facts and schema rules), a multi-shot
clingo Control that grounds horizon by horizon and solves under bounds and
time limits (plans read back as ground actions), the ground task read off
``base`` with the facts derived from it, and one view as a self-contained
program for plain clingo.

Modules:

- ``compiler``: a task as facts plus generated schema rules (``compile_task``);
- ``adl_rules``: the rules of conditional effects and axioms (the normal form's);
- ``terms``: task names as ASP terms in the generated rules;
- ``encodings``: where the shipped ``.lp`` files are, per mode;
- ``session``: ``HorizonSession``: one Control, grounded and solved shot by shot;
- ``grounding``: the ground task read back from ``base``; action order, landmark, mutex facts;
- ``symbols``: clingo symbols to the task's terms and back;
- ``fixed_horizon``: the incremental encodings unrolled to one horizon, for plain clingo;
- ``program_text``: one view as a self-contained program (``vbp-asp compile``).
"""
