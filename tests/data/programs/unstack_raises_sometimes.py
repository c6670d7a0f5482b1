# Hand-written test fixture (not model output): the Figure 5 Unstack program with a bug that
# raises for part of the parameter space (x_offset > 0.01). CCSP must count those samples as
# a program-error mode and keep sampling.


def gen_plan(initial: RavenBelief, x_clear1: float, y_clear1: float,
             x_offset: float, y_offset: float):
    if x_offset > 0.01:
        raise ValueError("x_offset is too far from the bowl centre")
    green = next(o for o in initial.objects.values()
                 if o.category == "block" and o.color == "green")
    gx, gy, gz = green.pose.point
    above = sorted((o for o in initial.objects.values()
                    if o.category == "block" and o is not green
                    and abs(o.pose.point[0] - gx) < BLOCK_SIZE / 2
                    and abs(o.pose.point[1] - gy) < BLOCK_SIZE / 2
                    and o.pose.point[2] > gz), key=lambda o: -o.pose.point[2])
    plan = []
    for k, block in enumerate(above):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x_clear1, y_clear1, BLOCK_SIZE / 2 + k * BLOCK_SIZE]))
    plan.append(Action("pick", green.pose.point))
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    plan.append(Action("place", [x + x_offset, y + y_offset, z + BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "x_clear1": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "y_clear1": ContinuousSampler(y_min + 0.05, y_max - 0.05),
        "x_offset": ContinuousSampler(-0.02, 0.02),
        "y_offset": ContinuousSampler(-0.02, 0.02),
    }
