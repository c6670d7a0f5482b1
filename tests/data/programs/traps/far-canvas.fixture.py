# Hand-written test fixture (not model output): the repaired far-canvas program. The same
# pentagram of radius 15, moved to the near edge of the canvas (canvas y 80-84, its top point
# at most 99, still inside), where every point and hover of the pen is in the UR5e's reach.
def gen_plan(initial: TurtleState, cx: float, cy: float, rotation: float):
    r = 15.0
    points = []
    for k in range(5):
        angle = math.radians(90.0 + rotation + 72.0 * k)
        points.append((cx + r * math.cos(angle), cy + r * math.sin(angle)))
    plan = []
    for k in range(5):
        x1, y1 = points[k]
        x2, y2 = points[(k + 2) % 5]
        plan.append(Action("draw_line", [x1, y1, x2, y2]))
    return plan


def gen_domain(initial: TurtleState):
    return {
        "cx": ContinuousSampler(40.0, 60.0),
        "cy": ContinuousSampler(80.0, 84.0),
        "rotation": ContinuousSampler(0.0, 72.0),
    }
