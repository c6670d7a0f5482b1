# Hand-written test fixture (not model output): the first plan for "Put the green block in the
# green bowl without moving the blue blocks". It leaves the blue blocks alone, but one of them
# stands 1.8-2.2 cm from the green block along y, the axis the fingers close on: the centred
# grasp collides with it in every sample.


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
