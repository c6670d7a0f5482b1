# Benchmark fixture derived from recorded model output: the program of
# data/transcripts/packing-seed1.jsonl (InstructFlow, round 0, recorded from a model through
# the exchange), with its one parameter `spread` sampled over [0, 0.10] instead of the model's
# [0.05, 0.06]. The guided benchmark's packing family (bench/ccsp/guided/families.txt): five
# blocks in a plus inside the 0.16 m square, with a finger gap between them.
def gen_plan(initial, spread):
    objs = initial.objects
    z = BLOCK_SIZE / 2
    cx, cy = float(TABLE_CENTER[0]), float(TABLE_CENTER[1])
    plan = []

    # Subgoal 1: Pick object_0 from (0.08, -0.49, 0.02), where it sits on the region's edge.
    plan.append(Action("pick", objs["object_0"].pose.point))

    # Subgoal 2: Place object_0 on the table at the region centre (0.0, -0.5, 0.02).
    plan.append(Action("place", [cx, cy, z]))

    # Subgoal 3: Pick object_1 from (0.08, -0.64, 0.02).
    plan.append(Action("pick", objs["object_1"].pose.point))

    # Subgoal 4: Place object_1 on the table at the far-right corner slot (0.055, -0.555, 0.02), clear of object_0.
    plan.append(Action("place", [cx + spread, cy - spread, z]))

    # Subgoal 5: Pick object_2 from (-0.17, -0.55, 0.02).
    plan.append(Action("pick", objs["object_2"].pose.point))

    # Subgoal 6: Place object_2 on the table at the far-left corner slot (-0.055, -0.555, 0.02), clear of the other blocks.
    plan.append(Action("place", [cx - spread, cy - spread, z]))

    # Subgoal 7: Pick object_4 from (0.04, -0.34, 0.02).
    plan.append(Action("pick", objs["object_4"].pose.point))

    # Subgoal 8: Place object_4 on the table at the near-right corner slot (0.055, -0.445, 0.02), clear of the other blocks.
    plan.append(Action("place", [cx + spread, cy + spread, z]))

    # Subgoal 9: Pick object_3 from (0.17, -0.32, 0.02).
    plan.append(Action("pick", objs["object_3"].pose.point))

    # Subgoal 10: Place object_3 on the table at the near-left corner slot (-0.055, -0.445, 0.02), clear of the other blocks. All five blocks are now inside the central 0.16 m square.
    plan.append(Action("place", [cx - spread, cy + spread, z]))

    return plan


def gen_domain(initial):
    return {
        # Offset of each corner block from the centre, on both x and y.
        "spread": ContinuousSampler(0.0, 0.10),
    }
