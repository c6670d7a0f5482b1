# Hand-written test fixture (not model output): the repaired tight-row plan. The end block on
# the -y side has only the green block beside it, so it is grasped `s` (1.5-2.05 cm) off its
# centre, away from the green block (the attach radius is 2.5 cm), and set down on a free spot;
# then the green block, whose remaining neighbour is on +y, is grasped `s` off centre towards
# -y and put in the bowl, the place shifted by the same offset so it lands centred.


def _row(initial):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    green = next(o for o in blocks if o.color == "green")
    gx, gy, _ = green.pose.point
    below = min((o for o in blocks if o is not green and abs(o.pose.x - gx) < 0.02
                 and -0.08 < o.pose.y - gy < 0), key=lambda o: gy - o.pose.y)
    return green, below


def gen_plan(initial: RavenBelief, s: float, free_x: float, free_y: float):
    green, below = _row(initial)
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    lx, ly, lz = below.pose.point
    gx, gy, gz = green.pose.point
    bx, by, bz = bowl.pose.point
    return [
        Action("pick", [lx, ly - s, lz]),
        Action("place", [free_x, free_y - s, BLOCK_SIZE / 2]),
        Action("pick", [gx, gy - s, gz]),
        Action("place", [bx, by - s, bz + BLOCK_SIZE / 2]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "s": ContinuousSampler(0.015, 0.0205),
        "free_x": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "free_y": ContinuousSampler(y_min + 0.05, y_max - 0.05),
    }
