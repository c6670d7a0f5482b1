# Hand-written test fixture (not model output): the first plan for the line goal, ignoring its
# side constraint: the first five blocks in a line along x centred on the table, at a sampled y.
# CCSP finds a plan, but the line itself reaches into the left half (x < 0): the goal check
# refuses it.


def gen_plan(initial: RavenBelief, y: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"][:5]
    plan = []
    for i, block in enumerate(blocks):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [TABLE_CENTER[0] + (i - 2) * 0.05, y, BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    (_, _), (y_min, y_max), _ = TABLE_BOUNDS
    return {"y": ContinuousSampler(y_min + 0.05, y_max - 0.05)}
