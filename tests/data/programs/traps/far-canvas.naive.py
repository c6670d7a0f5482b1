# Hand-written test fixture (not model output): the first plan the far-canvas goal text
# suggests. A pentagram of the asked radius 15 in the middle of the canvas. The canvas lies
# farther from the robot than the state text can show, and the star's lower points (toward
# canvas y = 0, away from the robot) are out of reach of the UR5e holding the pen, so the
# embodied twin reports IK Failure in every sample.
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
        "cx": ContinuousSampler(45.0, 55.0),
        "cy": ContinuousSampler(45.0, 55.0),
        "rotation": ContinuousSampler(0.0, 72.0),
    }
