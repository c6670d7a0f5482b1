# Hand-written benchmark fixture (not model output): the paper's Pyramid program (Appendix
# B.2.3) with the base offset free over 1 to 3 block sizes. Only offsets of about 1.05 to 1.25
# block sizes (tests/data/programs/pyramid_narrow_offset.py) let the top block rest on both
# base blocks, so most samples end in an unstable top placement.


def gen_plan(initial: RavenBelief, base_x: float, base_y: float, offset_x: float):
    plan = []
    blocks = [obj for obj in initial.objects.values() if obj.category == "block"]
    block1, block2, block3 = blocks[:3]
    plan.append(Action("pick", block1.pose.point))
    plan.append(Action("place", [base_x, base_y, BLOCK_SIZE / 2]))
    plan.append(Action("pick", block2.pose.point))
    plan.append(Action("place", [base_x + offset_x, base_y, BLOCK_SIZE / 2]))
    plan.append(Action("pick", block3.pose.point))
    plan.append(Action("place", [base_x + offset_x / 2, base_y, BLOCK_SIZE * 1.5]))
    return plan


def gen_domain(initial: RavenBelief):
    (x_min, x_max), (y_min, y_max), _ = TABLE_BOUNDS
    return {
        "base_x": ContinuousSampler(x_min + 0.05, x_max - 0.2),
        "base_y": ContinuousSampler(y_min + 0.05, y_max - 0.05),
        "offset_x": ContinuousSampler(BLOCK_SIZE, 3 * BLOCK_SIZE),
    }
