# Hand-written test fixture (not model output): the repaired table-only plan. It builds the
# pyramid from blocks that rest on the table with nothing on them, so no block that starts on
# another block is touched, and none has to be.


def _clear_table_blocks(initial):
    blocks = [o for o in initial.objects.values() if o.category == "block"]

    def covered(b):
        return any(o is not b and abs(o.pose.x - b.pose.x) < BLOCK_SIZE
                   and abs(o.pose.y - b.pose.y) < BLOCK_SIZE and o.pose.z > b.pose.z
                   for o in blocks)

    return [b for b in blocks if b.pose.z < BLOCK_SIZE and not covered(b)]


def gen_plan(initial: RavenBelief, base_x: float, base_y: float, offset_x: float):
    b1, b2, b3 = _clear_table_blocks(initial)[:3]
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
