# Hand-written program (not a model answer) for sort-into-bowls.toml: `instructflow solve --task-file
# examples/tasks/sort-into-bowls.toml --program examples/tasks/sort-into-bowls.program.py`.
# Every block goes into the bowl of its colour, at a sampled offset from the bowl centre.


def gen_plan(initial, dx, dy):
    plan = []
    bowls = {o.color: o for o in initial.objects.values() if o.category == "bowl"}
    for name in sorted(initial.objects):
        block = initial.objects[name]
        if block.category != "block" or block.color not in bowls:
            continue
        # Subgoal 1: pick the block
        plan.append(Action("pick", block.pose.point))
        # Subgoal 2: place it in the bowl of its colour
        x, y, z = bowls[block.color].pose.point
        plan.append(Action("place", [x + dx, y + dy, z + BLOCK_SIZE / 2]))
    return plan


def gen_domain(initial):
    return {"dx": ContinuousSampler(-0.02, 0.02), "dy": ContinuousSampler(-0.02, 0.02)}
