# Hand-written test fixture (not model output): the repaired bowl-swap plan. Each bowl holds the
# other colour's block, so one block is moved twice: the red block out of the green bowl to a
# free spot on the table, the green block into the green bowl, then the red block from that
# spot into the red bowl.


def _find(initial, category, color):
    return next(o for o in initial.objects.values()
                if o.category == category and o.color == color)


def gen_plan(initial: RavenBelief, free_x: float, free_y: float):
    red, green = _find(initial, "block", "red"), _find(initial, "block", "green")
    red_bowl, green_bowl = _find(initial, "bowl", "red"), _find(initial, "bowl", "green")
    spot = [free_x, free_y, BLOCK_SIZE / 2]
    gx, gy, gz = green_bowl.pose.point
    rx, ry, rz = red_bowl.pose.point
    return [
        Action("pick", red.pose.point),
        Action("place", spot),
        Action("pick", green.pose.point),
        Action("place", [gx, gy, gz + BLOCK_SIZE / 2]),
        Action("pick", spot),
        Action("place", [rx, ry, rz + BLOCK_SIZE / 2]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "free_x": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "free_y": ContinuousSampler(y_min + 0.05, y_max - 0.05),
    }
