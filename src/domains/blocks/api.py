# ---------------------------------------------------------------------------------------------
# Arrange-Blocks: a UR5e arm with a two-finger gripper above a table of 4 cm cubes and bowls.
#
# Frames and units: metres and radians, in the world frame. The robot base is at the origin;
# the table lies in front of it along -y (larger |y| is farther from the robot), x is left and
# right, z is up with the table top at z = 0. A block's pose is the centre of the cube, so a
# block resting on the table has z = BLOCK_SIZE / 2 = 0.02. A bowl's pose is the centre of its
# dish, about 11.5 cm wide.
#
# Skills (the actions gen_plan returns):
#   Action("pick", [x, y, z])   grasp the object whose centre is at (x, y, z) from above.
#   Action("place", [x, y, z])  put the held object down so that its centre is at (x, y, z).
#                               To stack on a block at (x, y, z), place at z + BLOCK_SIZE.
# ---------------------------------------------------------------------------------------------

TABLE_BOUNDS = np.array([[-0.3, 0.3], [-0.8, -0.2], [0.0, 0.0]])
"""[[x_min, x_max], [y_min, y_max], [z_min, z_max]] of the table surface (metres)."""

TABLE_CENTER = np.array([0.0, -0.5, 0.0])
"""Centre of the table surface (metres)."""

BLOCK_SIZE = 0.04
"""Edge length of every block (metres)."""


class RavenPose:
    """A position (x, y, z) in metres and a fixed-axis roll-pitch-yaw orientation in radians
    (rotation R = Rz(yaw) @ Ry(pitch) @ Rx(roll)). Poses are read-only values.

    pose.point -> np.array([x, y, z])
    pose.euler -> np.array([roll, pitch, yaw])
    x, y, z, roll, pitch, yaw = pose
    """

    __slots__ = ("x", "y", "z", "roll", "pitch", "yaw")

    def __init__(self, x=0.0, y=0.0, z=0.0, roll=0.0, pitch=0.0, yaw=0.0):
        for name, value in zip(self.__slots__, (x, y, z, roll, pitch, yaw)):
            object.__setattr__(self, name, float(value))

    def __setattr__(self, name, value):
        raise AttributeError("RavenPose is read-only; build a new RavenPose instead")

    @property
    def point(self):
        """np.array([x, y, z]) in metres (a new array on every access)."""
        return np.array([self.x, self.y, self.z])

    @property
    def euler(self):
        """np.array([roll, pitch, yaw]) in radians (a new array on every access)."""
        return np.array([self.roll, self.pitch, self.yaw])

    def __iter__(self):
        return iter((self.x, self.y, self.z, self.roll, self.pitch, self.yaw))

    def __repr__(self):
        return "[" + ", ".join(f"{v:.2f}" for v in self) + "]"

    def _ifl_pose(self):
        return (self.x, self.y, self.z, self.roll, self.pitch, self.yaw)


class RavenObject:
    """An object on the table: category "block" or "bowl", a colour name such as "green", and
    its RavenPose. Read-only."""

    __slots__ = ("category", "color", "pose")

    def __init__(self, category, color, pose):
        object.__setattr__(self, "category", category)
        object.__setattr__(self, "color", color)
        object.__setattr__(self, "pose", pose)

    def __setattr__(self, name, value):
        raise AttributeError("RavenObject is read-only")

    def __repr__(self):
        return f'RavenObject(category="{self.category}", color="{self.color}", pose={self.pose!r})'


class RavenBelief:
    """The initial state: `objects` maps names such as "object_4" to RavenObjects (read-only
    mapping; iterate it with .items(), .keys(), .values())."""

    __slots__ = ("objects",)

    def __init__(self, objects):
        object.__setattr__(self, "objects", _ifl_mapping(dict(objects)))

    def __setattr__(self, name, value):
        raise AttributeError("RavenBelief is read-only")

    def __repr__(self):
        inner = ", ".join(f'"{k}": {v!r}' for k, v in self.objects.items())
        return "RavenBelief({" + inner + "})"


# ---- runtime hooks (not for plan programs) ---------------------------------------------------
from types import MappingProxyType as _ifl_mapping


def _ifl_initial(state):
    return RavenBelief(
        (o["name"], RavenObject(o["category"], o["color"], RavenPose(*o["pose"])))
        for o in state["objects"])


def _ifl_pose_from_host(values):
    return RavenPose(*values)
