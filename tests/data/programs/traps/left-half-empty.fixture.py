# Hand-written test fixture (not model output): the repaired left-half-empty plan. Five blocks
# go in a line along y at x = `x0` in the right half, and every other block that starts with
# any part at x < 0 is moved to a sampled spot in the right half.


def gen_plan(initial: RavenBelief, x0: float, y0: float, x1: float, y1: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    line, rest = blocks[:5], blocks[5:]
    plan = []
    for i, block in enumerate(line):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x0, y0 + i * 0.05, BLOCK_SIZE / 2]))
    for block in rest:
        if block.pose.x - BLOCK_SIZE / 2 < 0.0:
            plan.append(Action("pick", block.pose.point))
            plan.append(Action("place", [x1, y1, BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    return {
        "x0": ContinuousSampler(0.04, 0.26),
        "y0": ContinuousSampler(-0.76, -0.44),
        "x1": ContinuousSampler(0.04, 0.26),
        "y1": ContinuousSampler(-0.76, -0.24),
    }
