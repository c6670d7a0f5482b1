# Hand-written test and benchmark fixture (not a model answer): a pentagram whose centre,
# radius and rotation are all free. Most draws leave the canvas or cut an obstacle, so CCSP
# rejects them; the rest are feasible stars.
def gen_plan(initial: TurtleState, cx: float, cy: float, r: float, rotation: float):
    corners = []
    for k in range(5):
        angle = math.radians(90.0 + rotation + 72.0 * k)
        corners.append((cx + r * math.cos(angle), cy + r * math.sin(angle)))
    # Every second corner: 0-2, 1-3, 2-4, 3-0, 4-1.
    return [Action("draw_line", [*corners[k], *corners[(k + 2) % 5]]) for k in range(5)]


def gen_domain(initial: TurtleState):
    (x_min, x_max), (y_min, y_max) = CANVAS_BOUNDS
    return {
        "cx": ContinuousSampler(x_min, x_max),
        "cy": ContinuousSampler(y_min, y_max),
        "r": ContinuousSampler(5.0, 45.0),
        "rotation": ContinuousSampler(0.0, 72.0),
    }
