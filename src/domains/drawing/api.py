# ---------------------------------------------------------------------------------------------
# Draw: a pen draws straight lines on a square canvas scattered with circular obstacles.
#
# Frame and units: canvas units, x to the right and y up. The canvas is the square
# [0, 100] x [0, 100] (CANVAS_BOUNDS); every line endpoint must lie inside it.
#
# Skill (the only action gen_plan may return):
#   Action("draw_line", [x1, y1, x2, y2])   draw the straight line from (x1, y1) to (x2, y2).
#
# A line must keep clear of every obstacle: it may not come within obstacle.radius + 1 of the
# obstacle's centre. Obstacles cannot be moved or removed; draw around them.
# ---------------------------------------------------------------------------------------------

CANVAS_BOUNDS = np.array([[0.0, 100.0], [0.0, 100.0]])
"""[[x_min, x_max], [y_min, y_max]] of the canvas (canvas units)."""

CANVAS_SIZE = 100.0
"""Width and height of the canvas."""

OBSTACLE_MARGIN = 1.0
"""A line must stay farther than obstacle.radius + OBSTACLE_MARGIN from an obstacle's centre."""


class Obstacle:
    """A circular obstacle: its name ("obstacle_0"), centre (x_pos, y_pos), radius and colour
    name ("pink"). Read-only."""

    __slots__ = ("name", "x_pos", "y_pos", "radius", "color")

    def __init__(self, name, x_pos, y_pos, radius, color):
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "x_pos", float(x_pos))
        object.__setattr__(self, "y_pos", float(y_pos))
        object.__setattr__(self, "radius", float(radius))
        object.__setattr__(self, "color", color)

    def __setattr__(self, name, value):
        raise AttributeError("Obstacle is read-only")

    @property
    def center(self):
        """np.array([x_pos, y_pos]) (a new array on every access)."""
        return np.array([self.x_pos, self.y_pos])

    def __repr__(self):
        return (f'Obstacle(name="{self.name}", x_pos={round(self.x_pos, 2)}, '
                f'y_pos={round(self.y_pos, 2)}, radius={round(self.radius, 2)}, '
                f'color="{self.color}")')


class DrawnLine:
    """A line already on the canvas, from (p1_x, p1_y) to (p2_x, p2_y). Read-only."""

    __slots__ = ("p1_x", "p1_y", "p2_x", "p2_y")

    def __init__(self, p1_x, p1_y, p2_x, p2_y):
        for name, value in zip(self.__slots__, (p1_x, p1_y, p2_x, p2_y)):
            object.__setattr__(self, name, float(value))

    def __setattr__(self, name, value):
        raise AttributeError("DrawnLine is read-only")

    def __repr__(self):
        return f"DrawnLine({self.p1_x}, {self.p1_y}, {self.p2_x}, {self.p2_y})"


class TurtleState:
    """The initial state: `obstacles`, a tuple of Obstacle, and `drawn_lines`, a tuple of the
    DrawnLine already on the canvas (usually empty). Read-only."""

    __slots__ = ("obstacles", "drawn_lines")

    def __init__(self, obstacles=(), drawn_lines=()):
        object.__setattr__(self, "obstacles", tuple(obstacles))
        object.__setattr__(self, "drawn_lines", tuple(drawn_lines))

    def __setattr__(self, name, value):
        raise AttributeError("TurtleState is read-only")

    def __repr__(self):
        return "TurtleState(obstacles=[" + ", ".join(repr(o) for o in self.obstacles) + "])"


# ---- runtime hooks (not for plan programs) ---------------------------------------------------
def _ifl_initial(state):
    return TurtleState(
        [Obstacle(o["name"], o["x_pos"], o["y_pos"], o["radius"], o["color"])
         for o in state["obstacles"]],
        [DrawnLine(*line) for line in state.get("drawn_lines", [])])
