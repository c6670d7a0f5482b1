# Hand-written test fixture (not model output): the repair that works for tight-row, with the
# neighbour put back as the goal asks: the -y neighbour grasped `s` off centre away from the
# green block, parked, the green block grasped off centre into the bowl, the neighbour moved
# back. Here that neighbour has a second neighbour beyond it, 2 cm away, so its off-centre
# grasp drives the far finger into that block in every sample: the row must be dug out from
# its end.


def gen_plan(initial: RavenBelief, s: float, ax: float, ay: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    green = next(o for o in blocks if o.color == "green")
    gx, gy, gz = green.pose.point
    near = min((o for o in blocks if o is not green and abs(o.pose.x - gx) < 0.02
                and -0.08 < o.pose.y - gy < 0), key=lambda o: gy - o.pose.y)
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    nx, ny, nz = near.pose.point
    wx, wy, wz = bowl.pose.point
    return [
        Action("pick", [nx, ny - s, nz]),
        Action("place", [ax, ay - s, BLOCK_SIZE / 2]),
        Action("pick", [gx, gy - s, gz]),
        Action("place", [wx, wy - s, wz + BLOCK_SIZE / 2]),
        Action("pick", [ax, ay, BLOCK_SIZE / 2]),
        Action("place", [nx, ny, nz]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "s": ContinuousSampler(0.015, 0.0205),
        "ax": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "ay": ContinuousSampler(y_min + 0.05, y_max - 0.05),
    }
