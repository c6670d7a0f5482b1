# Hand-written test fixture (not a model answer): a pentagram program for the drawing API.
# Five vertices on a circle of radius r around (cx, cy), joined every second vertex.
def gen_plan(initial: TurtleState, cx: float, cy: float, r: float, rotation: float):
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
    largest = max(initial.obstacles, key=lambda o: o.radius)
    return {
        "cx": ContinuousSampler(CANVAS_BOUNDS[0][0] + 10, CANVAS_BOUNDS[0][1] - 10),
        "cy": ContinuousSampler(CANVAS_BOUNDS[1][0] + 10, CANVAS_BOUNDS[1][1] - 10),
        "r": ContinuousSampler(5.0, max(6.0, largest.radius)),
        "rotation": DiscreteSampler([0.0, 18.0, 36.0]),
    }
