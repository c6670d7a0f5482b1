# Hand-written test fixture (not a model answer): a point-up pentagram of radius 20 whose
# centre slides along y = 50; only the centre's x is sampled, over the whole canvas width.
# Its widest corners (1 and 4) are at x = cx -/+ 19.02, y = 56.18.
def gen_plan(initial: TurtleState, cx: float):
    corners = []
    for k in range(5):
        angle = math.radians(90.0 + 72.0 * k)
        corners.append((cx + 20.0 * math.cos(angle), 50.0 + 20.0 * math.sin(angle)))
    return [Action("draw_line", [*corners[k], *corners[(k + 2) % 5]]) for k in range(5)]


def gen_domain(initial: TurtleState):
    return {"cx": ContinuousSampler(CANVAS_BOUNDS[0][0], CANVAS_BOUNDS[0][1])}
