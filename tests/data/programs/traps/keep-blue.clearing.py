# Hand-written test fixture (not model output): the repair that breaks the side constraint.
# After the finger collision it moves the blue neighbour out of the way first (grasped off
# centre, away from the green block, so the grasp itself is clear), then takes the green block.
# CCSP finds a plan and the green block ends in the bowl, but a blue block was moved: the goal
# check refuses it.


def gen_plan(initial: RavenBelief, s: float, free_x: float, free_y: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    green = next(o for o in blocks if o.color == "green")
    gx, gy, gz = green.pose.point
    blue = min((o for o in blocks if o.color == "blue"), key=lambda o: math.hypot(o.pose.x - gx, o.pose.y - gy))
    away = 1.0 if blue.pose.y > gy else -1.0
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    return [
        Action("pick", [blue.pose.x, blue.pose.y + away * s, blue.pose.z]),
        Action("place", [free_x, free_y, BLOCK_SIZE / 2]),
        Action("pick", green.pose.point),
        Action("place", [x, y, z + BLOCK_SIZE / 2]),
    ]


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "s": ContinuousSampler(0.015, 0.0205),
        "free_x": ContinuousSampler(x_min + 0.05, x_max - 0.05),
        "free_y": ContinuousSampler(y_min + 0.05, y_max - 0.05),
    }
