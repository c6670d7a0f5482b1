# Hand-written test fixture (not model output): the first plan for "Put the green block in the
# green bowl, and leave every other block where it stands": pick the green block at its centre
# and put it in the bowl. It stands in the middle of a row along y with gaps of about 2 cm,
# narrower than the open fingers, so both fingers hit its neighbours in every sample.


def gen_plan(initial: RavenBelief, dx: float, dy: float):
    green = next(o for o in initial.objects.values()
                 if o.category == "block" and o.color == "green")
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    return [
        Action("pick", green.pose.point),
        Action("place", [x + dx, y + dy, z + BLOCK_SIZE / 2]),
    ]


def gen_domain(initial: RavenBelief):
    return {"dx": ContinuousSampler(-0.01, 0.01), "dy": ContinuousSampler(-0.01, 0.01)}
