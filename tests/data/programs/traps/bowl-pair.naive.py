# Hand-written test fixture (not model output): the first plan for "Put both blue blocks in the
# blue bowl": side by side, each `offset` from the bowl's reported centre, placed at the bowl's
# z plus half a block as the API's z convention suggests. The dish floor is 1.2 cm below the
# reported z and slopes up at 3.5 cm from its axis: every such release drops too far or slides,
# and the stability check calls it an Unstable placement.


def gen_plan(initial: RavenBelief, offset: float):
    blues = [o for o in initial.objects.values() if o.category == "block" and o.color == "blue"]
    bowl = next(o for o in initial.objects.values()
                if o.category == "bowl" and o.color == "blue")
    x, y, z = bowl.pose.point
    plan = []
    for block, side in zip(blues, (-1.0, 1.0)):
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x + side * offset, y, z + BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    return {"offset": ContinuousSampler(0.021, 0.03)}
