# Hand-written benchmark fixture (not model output): a 3x3 one-layer packing. The nine blocks
# of bench/ccsp/guided/packing_3x3.scene.json go, by name, onto a 3x3 grid of pitch `s` around
# the packing square's centre, the row farthest from the robot first. The square is 0.16 m
# wide: the outer faces stay inside for s <= 0.06, and the fingers need a gap of about a
# centimetre between neighbours, s >= 0.05.


def gen_plan(initial: RavenBelief, s: float):
    names = sorted((n for n, o in initial.objects.items() if o.category == "block"),
                   key=lambda n: int(n.split("_")[1]))
    blocks = [initial.objects[n] for n in names]
    cx, cy = float(TABLE_CENTER[0]), float(TABLE_CENTER[1])
    slots = [(cx + i * s, cy + j * s) for j in (-1, 0, 1) for i in (-1, 0, 1)]
    plan = []
    for block, (x, y) in zip(blocks, slots):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x, y, BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    return {"s": ContinuousSampler(0.0, 0.12)}
