# Hand-written test fixture (not model output): the repaired bowl-pair plan. Both blue blocks go
# on the bowl's axis, one on the other, released low: the first with its centre `z0` above the
# table (the dish floor is at about 0.018, so a block resting on it has its centre at about
# 0.038), the second one block higher.


def gen_plan(initial: RavenBelief, dx: float, dy: float, z0: float):
    blues = [o for o in initial.objects.values() if o.category == "block" and o.color == "blue"]
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "blue")
    x, y, _ = bowl.pose.point
    plan = []
    for level, block in enumerate(blues):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x + dx, y + dy, z0 + level * BLOCK_SIZE]))
    return plan


def gen_domain(initial: RavenBelief):
    return {
        "dx": ContinuousSampler(-0.004, 0.004),
        "dy": ContinuousSampler(-0.004, 0.004),
        "z0": ContinuousSampler(0.038, 0.042),
    }
