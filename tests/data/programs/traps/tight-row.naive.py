# Hand-written test fixture (not model output): the first plan for "Put the green block in the
# green bowl". The green block sits in a row along y between two blocks 1.8-2.2 cm away; the
# open fingers close along y and need about 3.2 cm on each side, so the grasp collides with
# both neighbours in every sample.


def gen_plan(initial: RavenBelief, dx: float, dy: float):
    green = next(o for o in initial.objects.values()
                 if o.category == "block" and o.color == "green")
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    return [Action("pick", green.pose.point),
            Action("place", [x + dx, y + dy, z + BLOCK_SIZE / 2])]


def gen_domain(initial: RavenBelief):
    return {"dx": ContinuousSampler(-0.01, 0.01), "dy": ContinuousSampler(-0.01, 0.01)}
