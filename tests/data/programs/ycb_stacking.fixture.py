# Hand-written test fixture (not model output), in the shape a model writes for YCB-Stacking:
# the strawberry goes on top of the potted meat can, whose flat top is the easiest support.


def _find(initial, category):
    return next(name for name, o in initial.objects.items() if o.category == category)


def gen_plan(initial: RavenBelief, grasp, dx: float, dy: float, yaw: float):
    top = initial.objects[_find(initial, "strawberry")]
    base = initial.objects[_find(initial, "potted_meat_can")]
    x, y, z = base.pose.point
    target = RavenPose(x=x + dx, y=y + dy, z=z + base.top_offset + top.bottom_offset, yaw=yaw)
    return [
        Action("pick", [top.name, grasp]),
        Action("place", [top.name, grasp, target]),
    ]


def gen_domain(initial: RavenBelief):
    return {
        "grasp": GraspSampler(_find(initial, "strawberry")),
        "dx": ContinuousSampler(-0.01, 0.01),
        "dy": ContinuousSampler(-0.01, 0.01),
        "yaw": ContinuousSampler(-math.pi, math.pi),
    }
