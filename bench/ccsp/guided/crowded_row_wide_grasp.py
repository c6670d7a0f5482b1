# Hand-written benchmark fixture (not model output): tests/data/programs/traps/crowded-row.fixture.py
# with the grasp offset `s` sampled over ±3 cm instead of its feasible 1.5-2.05 cm (the guided
# benchmark's placement-next-to-clutter family, bench/ccsp/guided/families.txt). The repaired crowded-row plan. The green block
# is the middle of a row of five along y (the axis the fingers close on) with gaps of about 2
# cm, too narrow for an open finger, and the goal wants every other block back where it stood.
# So the -y side is dug out from its end: each end block is grasped `s` (1.5-2.05 cm) off
# centre, away from its one neighbour, and parked on a free spot (the place shifted by `s` so
# it lands centred there); the green block, now an end, goes into the bowl the same way; then
# the two parked blocks are moved a second time, back to where they stood, nearest first.


def _minus_side(initial):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    green = next(o for o in blocks if o.color == "green")
    gx, gy, _ = green.pose.point
    row = [o for o in blocks if o is not green and abs(o.pose.x - gx) < 0.02
           and -0.14 < o.pose.y - gy < 0]
    near, far = sorted(row, key=lambda o: gy - o.pose.y)
    return green, near, far


def gen_plan(initial: RavenBelief, s: float, ax: float, ay: float, bx: float, by: float):
    green, near, far = _minus_side(initial)
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    fx, fy, fz = far.pose.point
    nx, ny, nz = near.pose.point
    gx, gy, gz = green.pose.point
    wx, wy, wz = bowl.pose.point
    a = [ax, ay, BLOCK_SIZE / 2]
    b = [bx, by, BLOCK_SIZE / 2]
    return [
        Action("pick", [fx, fy - s, fz]),
        Action("place", [ax, ay - s, BLOCK_SIZE / 2]),
        Action("pick", [nx, ny - s, nz]),
        Action("place", [bx, by - s, BLOCK_SIZE / 2]),
        Action("pick", [gx, gy - s, gz]),
        Action("place", [wx, wy - s, wz + BLOCK_SIZE / 2]),
        Action("pick", b),
        Action("place", [nx, ny, nz]),
        Action("pick", a),
        Action("place", [fx, fy, fz]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "s": ContinuousSampler(-0.03, 0.03),
        "ax": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "ay": ContinuousSampler(y_min + 0.05, y_max - 0.05),
        "bx": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "by": ContinuousSampler(y_min + 0.05, y_max - 0.05),
    }
