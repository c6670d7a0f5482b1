# Hand-written test fixture (not model output): the naive Unstack program that picks the
# green block directly, although other blocks are stacked on it. Every sample collides at
# step 0; CCSP's feedback names the blocks above.


def gen_plan(initial: RavenBelief, x_offset: float, y_offset: float):
    green = next(o for o in initial.objects.values()
                 if o.category == "block" and o.color == "green")
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "green")
    x, y, z = bowl.pose.point
    return [
        Action("pick", green.pose.point),
        Action("place", [x + x_offset, y + y_offset, z + BLOCK_SIZE / 2]),
    ]


def gen_domain(initial: RavenBelief):
    return {
        "x_offset": ContinuousSampler(-0.02, 0.02),
        "y_offset": ContinuousSampler(-0.02, 0.02),
    }
