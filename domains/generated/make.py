"""The generated instances of this folder: IPC blocksworld (4 operators) and miconic
at sizes beyond the IPC sets, seeded, so `python3 make.py` rewrites the same files.

blocksworld/bw-N-S.pddl: N blocks in random towers (a tower ends after each block
with probability 0.3), to be rebuilt as other random towers. miconic/mic-F-P-S.pddl:
F floors, P passengers with random origin and destination, the lift at f0.
"""
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def blocks(n: int, seed: int) -> str:
    rng = random.Random(seed)

    def towers() -> list[list[str]]:
        names = [f'b{i}' for i in range(n)]
        rng.shuffle(names)
        found, tower = [], []
        for name in names:
            tower.append(name)
            if rng.random() < 0.3:
                found.append(tower)
                tower = []
        if tower:
            found.append(tower)
        return found

    init, goal = towers(), towers()
    facts = ['(HANDEMPTY)']
    for tower in init:
        facts.append(f'(ONTABLE {tower[0]})')
        facts += [f'(ON {tower[i + 1]} {tower[i]})' for i in range(len(tower) - 1)]
        facts.append(f'(CLEAR {tower[-1]})')
    wanted = [f'(ON {tower[i + 1]} {tower[i]})' for tower in goal for i in range(len(tower) - 1)]
    return (f"(define (problem bw-{n}-{seed}) (:domain BLOCKS) "
            f"(:objects {' '.join(f'b{i}' for i in range(n))} - block)\n"
            f"(:INIT {' '.join(facts)})\n(:goal (AND {' '.join(wanted)})))\n")


def miconic(floors: int, passengers: int, seed: int) -> str:
    rng = random.Random(seed)
    levels = [f'f{i}' for i in range(floors)]
    people = [f'p{i}' for i in range(passengers)]
    facts = [f'(above {levels[i]} {levels[j]})' for i in range(floors) for j in range(i + 1, floors)]
    for person in people:
        origin, destination = rng.sample(levels, 2)
        facts += [f'(origin {person} {origin})', f'(destin {person} {destination})']
    facts.append(f'(lift-at {levels[0]})')
    wanted = [f'(served {person})' for person in people]
    return (f"(define (problem mic-{floors}-{passengers}-{seed}) (:domain miconic) "
            f"(:objects {' '.join(people)} - passenger {' '.join(levels)} - floor)\n"
            f"(:init {' '.join(facts)})\n(:goal (and {' '.join(wanted)})))\n")


for size in (10, 15, 20, 25, 30, 40):
    for seed in (1, 2):
        with open(os.path.join(HERE, 'blocksworld', f'bw-{size}-{seed}.pddl'), 'w') as out:
            out.write(blocks(size, seed))
for floors, passengers in ((8, 4), (12, 6), (16, 8), (20, 10), (30, 15), (40, 20)):
    for seed in (1, 2):
        with open(os.path.join(HERE, 'miconic', f'mic-{floors}-{passengers}-{seed}.pddl'), 'w') as out:
            out.write(miconic(floors, passengers, seed))
