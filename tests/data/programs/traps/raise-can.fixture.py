# Hand-written test fixture (not model output): the repaired raise-can plan. The apple and the
# pear are round on top, so the can goes on the power drill, whose barrel (a flat top 5.7 cm
# up, 5.5 cm wide and 18 cm long, centred at (-0.015, 0.052) in the drill's frame) carries the
# can's 6 cm width with its long side along the barrel. The can is grasped near its centre
# across its 6 cm side (a grasp far out along the can can slip in execution).


def _find(initial, category):
    return next(name for name, o in initial.objects.items() if o.category == category)


def gen_plan(initial: RavenBelief, gx: float, dx: float, dy: float, flip: int):
    can = initial.objects[_find(initial, "potted_meat_can")]
    drill = initial.objects[_find(initial, "power_drill")]
    grasp = RavenGrasp(x=gx, y=0.0, z=0.005, roll=math.pi, pitch=0.0, yaw=math.pi / 2)
    on_barrel = drill.pose.multiply(RavenPose(x=-0.015 + dx, y=0.052 + dy))
    x, y, _ = on_barrel.point
    target = RavenPose(x=x, y=y, z=drill.pose.z + drill.top_offset + can.bottom_offset,
                      yaw=drill.pose.yaw + flip * math.pi)
    return [
        Action("pick", [can.name, grasp]),
        Action("place", [can.name, grasp, target]),
    ]


def gen_domain(initial: RavenBelief):
    return {
        "gx": ContinuousSampler(-0.01, 0.01),
        "dx": ContinuousSampler(-0.02, 0.02),
        "dy": ContinuousSampler(-0.005, 0.005),
        "flip": DiscreteSampler([0, 1]),
    }
