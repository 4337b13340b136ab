# Views of IPC blocksworld (4 operators, typed; ../../../shared/benchmarks/
# blocksworld/domain.pddl): which block stands on which first, the hand later.
# View 1 plans the towers without the gripper: unstack/pick-up leave a block
# nowhere (neither on a block nor on the table) until stack/put-down places it,
# so several blocks can be "in the air" at once; view 2 adds the one-block hand.
groups:
  towers: ["on", ontable, clear]
  hand:   [handempty, holding]
views:
  - [towers]
  - [towers, hand]
