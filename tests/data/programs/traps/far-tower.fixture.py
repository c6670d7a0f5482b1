# Hand-written test fixture (not model output): the repaired far-tower plan. Blocks 2-4 go
# straight up on the red block; the fifth is placed `lean` (1.1-1.4 cm) nearer the robot base,
# inside the 1.5 cm the goal allows, which brings the hover above it back into reach. Its
# centre stays over the block below, so it rests there.


def gen_plan(initial: RavenBelief, lean: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    red = next(o for o in blocks if o.color == "red")
    x, y, z = red.pose.point
    # Nearest first (the arm's swing to the tower then passes over fewer blocks).
    others = sorted((o for o in blocks if o is not red), key=lambda o: math.hypot(o.pose.x - x, o.pose.y - y))
    r = math.hypot(x, y)  # the base axis is at the origin
    plan = []
    for level, block in enumerate(others, start=1):
        shift = lean if level == len(others) else 0.0
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x - shift * x / r, y - shift * y / r, z + level * BLOCK_SIZE]))
    return plan


def gen_domain(initial: RavenBelief):
    return {"lean": ContinuousSampler(0.011, 0.014)}
