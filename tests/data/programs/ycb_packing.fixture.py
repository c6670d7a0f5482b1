# Hand-written test fixture (not model output), in the shape a model writes for YCB-Packing:
# the banana goes to the table centre with a sampled yaw, one strawberry into the hollow of its
# curve (the banana's +x side) and the other against its back (-x side), both computed in the
# banana's frame so that every centre stays within 0.06 of the table centre. Each object is
# picked with a grasp drawn for it.


def _by_category(initial, category):
    return sorted(name for name, o in initial.objects.items() if o.category == category)


def gen_plan(initial: RavenBelief,
             grasp_banana, grasp_s1, grasp_s2,
             banana_yaw: float, hollow_dx: float, back_dx: float, s1_dy: float, s2_dy: float):
    cx, cy, _ = TABLE_CENTER
    banana = _by_category(initial, "banana")[0]
    s1, s2 = _by_category(initial, "strawberry")
    b = initial.objects[banana]
    # The banana's frame 1.5 cm towards its hollow from the centre, so both sides fit.
    banana_pose = RavenPose(x=cx, y=cy, z=b.bottom_offset, yaw=banana_yaw).multiply(
        RavenPose(x=0.015))
    plan = [Action("pick", [banana, grasp_banana]),
            Action("place", [banana, grasp_banana, banana_pose])]
    for name, grasp, dx, dy in ((s1, grasp_s1, hollow_dx, s1_dy), (s2, grasp_s2, back_dx, s2_dy)):
        obj = initial.objects[name]
        spot = banana_pose.multiply(RavenPose(x=dx, y=dy))
        target = RavenPose(x=spot.x, y=spot.y, z=obj.bottom_offset, yaw=banana_yaw)
        plan.append(Action("pick", [name, grasp]))
        plan.append(Action("place", [name, grasp, target]))
    return plan


def gen_domain(initial: RavenBelief):
    banana = _by_category(initial, "banana")[0]
    s1, s2 = _by_category(initial, "strawberry")
    return {
        "grasp_banana": GraspSampler(banana),
        "grasp_s1": GraspSampler(s1),
        "grasp_s2": GraspSampler(s2),
        "banana_yaw": ContinuousSampler(-math.pi, math.pi),
        "hollow_dx": ContinuousSampler(0.025, 0.035),
        "back_dx": ContinuousSampler(-0.07, -0.06),
        "s1_dy": ContinuousSampler(-0.005, 0.005),
        "s2_dy": ContinuousSampler(-0.005, 0.005),
    }
