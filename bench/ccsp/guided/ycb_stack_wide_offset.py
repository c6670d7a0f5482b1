# Hand-written benchmark fixture (not model output): tests/data/programs/ycb_stacking.fixture.py
# with the offset on the can sampled over ±8 cm instead of ±1 cm (the guided benchmark's YCB
# stack family, bench/ccsp/guided/families.txt). In the shape a model writes for YCB-Stacking:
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
        "dx": ContinuousSampler(-0.08, 0.08),
        "dy": ContinuousSampler(-0.08, 0.08),
        "yaw": ContinuousSampler(-math.pi, math.pi),
    }
