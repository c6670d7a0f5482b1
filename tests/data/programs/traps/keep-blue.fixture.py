# Hand-written test fixture (not model output): the repaired keep-blue plan. The green block is
# grasped `s` (1.5-2.05 cm) off its centre, on the side away from the blue block, which moves the
# finger on that side clear of it (the attach radius is 2.5 cm); the place is shifted by the
# same offset so the block lands centred in the bowl. No blue block is touched.


def gen_plan(initial: RavenBelief, s: float):
    blocks = [o for o in initial.objects.values() if o.category == "block"]
    green = next(o for o in blocks if o.color == "green")
    gx, gy, gz = green.pose.point
    blue = min((o for o in blocks if o.color == "blue"), key=lambda o: math.hypot(o.pose.x - gx, o.pose.y - gy))
    away = -1.0 if blue.pose.y > gy else 1.0
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    return [Action("pick", [gx, gy + away * s, gz]),
            Action("place", [x, y + away * s, z + BLOCK_SIZE / 2])]


def gen_domain(initial: RavenBelief):
    return {"s": ContinuousSampler(0.015, 0.0205)}
