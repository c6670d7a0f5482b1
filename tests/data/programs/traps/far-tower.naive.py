# Hand-written test fixture (not model output): the first plan the far-tower goal text suggests.
# Every other block goes straight up on the red block, centred. The red block stands near the
# far edge, where the hover above a fifth block (0.33 m up) is out of the UR5e's reach, so the
# last place fails with IK Failure in every sample.


def gen_plan(initial: RavenBelief, dx: float, dy: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    red = next(o for o in blocks if o.color == "red")
    others = [o for o in blocks if o is not red]
    x, y, z = red.pose.point
    plan = []
    for level, block in enumerate(others, start=1):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x + dx, y + dy, z + level * BLOCK_SIZE]))
    return plan


def gen_domain(initial: RavenBelief):
    # A little slack for the placement, well inside the 1.5 cm the goal allows.
    return {"dx": ContinuousSampler(-0.0005, 0.0005), "dy": ContinuousSampler(-0.0005, 0.0005)}
