# Hand-written test fixture (not model output): the first plan for "Put the potted meat can on
# another object, resting on it with its bottom at least 5 cm above the table": the can goes
# on the object with the highest top, the apple (7.2 cm; the pear 6.6, the drill 5.7), centred
# within 1 cm, any yaw. The apple's top is round: the can slides off in almost every sample
# (`Unstable placement`), and where the drift stays under the threshold it ends on the table.


def _find(initial, category):
    return next(name for name, o in initial.objects.items() if o.category == category)


def gen_plan(initial: RavenBelief, grasp, dx: float, dy: float, yaw: float):
    can = initial.objects[_find(initial, "potted_meat_can")]
    base = max((o for o in initial.objects.values() if o is not can),
               key=lambda o: o.pose.z + o.top_offset)
    x, y, z = base.pose.point
    target = RavenPose(x=x + dx, y=y + dy, z=z + base.top_offset + can.bottom_offset, yaw=yaw)
    return [
        Action("pick", [can.name, grasp]),
        Action("place", [can.name, grasp, target]),
    ]


def gen_domain(initial: RavenBelief):
    return {
        "grasp": GraspSampler(_find(initial, "potted_meat_can")),
        "dx": ContinuousSampler(-0.01, 0.01),
        "dy": ContinuousSampler(-0.01, 0.01),
        "yaw": ContinuousSampler(-math.pi, math.pi),
    }
