# Hand-written test fixture (not model output): an Unstack program shaped like the paper's
# Figure 5. It clears the blocks stacked on the green block (top first) to sampled table spots,
# then puts the green block in the green bowl at a sampled offset from the bowl centre.


def _green_and_above(initial):
    green = next(o for o in initial.objects.values()
                 if o.category == "block" and o.color == "green")
    gx, gy, gz = green.pose.point
    above = [o for o in initial.objects.values()
             if o.category == "block" and o is not green
             and abs(o.pose.point[0] - gx) < BLOCK_SIZE / 2
             and abs(o.pose.point[1] - gy) < BLOCK_SIZE / 2
             and o.pose.point[2] > gz]
    above.sort(key=lambda o: -o.pose.point[2])
    return green, above


def gen_plan(initial: RavenBelief,
             x_clear1: float, y_clear1: float,
             x_clear2: float, y_clear2: float,
             x_offset: float, y_offset: float):
    plan = []
    green, above = _green_and_above(initial)
    spots = [(x_clear1, y_clear1), (x_clear2, y_clear2), (x_clear1, y_clear2)]
    # Subgoals 1..n: move every block on the green block to a clear spot on the table.
    for block, (x, y) in zip(above, spots):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x, y, BLOCK_SIZE / 2]))
    # Last subgoal: the green block into the green bowl.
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
        "x_clear2": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "y_clear2": ContinuousSampler(y_min + 0.05, y_max - 0.05),
        "x_offset": ContinuousSampler(-0.02, 0.02),
        "y_offset": ContinuousSampler(-0.02, 0.02),
    }
