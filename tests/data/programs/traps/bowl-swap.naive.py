# Hand-written test fixture (not model output): the first plan for "Put the green block in the
# green bowl and the red block in the red bowl": each block straight into its bowl. But the red
# block already lies in the green bowl and the green block in the red one, so the first place
# drives the green block into the red block (a held-object collision) in every sample.


def gen_plan(initial: RavenBelief, dx: float, dy: float):
    plan = []
    for color in ("green", "red"):
        block = next(o for o in initial.objects.values()
                     if o.category == "block" and o.color == color)
        bowl = next(o for o in initial.objects.values()
                    if o.category == "bowl" and o.color == color)
        x, y, z = bowl.pose.point
        plan.append(Action("pick", block.pose.point))
        plan.append(Action("place", [x + dx, y + dy, z + BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial: RavenBelief):
    return {"dx": ContinuousSampler(-0.01, 0.01), "dy": ContinuousSampler(-0.01, 0.01)}
