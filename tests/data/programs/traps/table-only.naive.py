# Hand-written test fixture (not model output): the first pyramid plan for "using only blocks
# that start on the table": it keeps the blocks resting at table height (z < BLOCK_SIZE) and
# builds the pyramid from the first three. A block at table height may have another block on
# it: lifting it drives it into that block (a held-object collision) in every sample, and
# clearing the top block first is what the goal forbids.


def gen_plan(initial: RavenBelief, base_x: float, base_y: float, offset_x: float):
    on_table = [o for o in initial.objects.values()
                if o.category == "block" and o.pose.z < BLOCK_SIZE]
    b1, b2, b3 = on_table[:3]
    return [
        Action("pick", b1.pose.point),
        Action("place", [base_x, base_y, BLOCK_SIZE / 2]),
        Action("pick", b2.pose.point),
        Action("place", [base_x + offset_x, base_y, BLOCK_SIZE / 2]),
        Action("pick", b3.pose.point),
        Action("place", [base_x + offset_x / 2, base_y, BLOCK_SIZE * 1.5]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "base_x": ContinuousSampler(x_min + 0.05, x_max - 0.2),
        "base_y": ContinuousSampler(y_min + 0.05, y_max - 0.05),
        "offset_x": ContinuousSampler(BLOCK_SIZE + 0.002, BLOCK_SIZE + 0.01),
    }
