# ---------------------------------------------------------------------------------------------
# Arrange-YCB: a UR5e arm with a two-finger gripper (Robotiq 2F-85, 85 mm stroke) above a table
# of household objects from the YCB set (banana, strawberry, potted_meat_can, apple, pear,
# power_drill).
#
# Frames and units: metres and radians, in the world frame. The robot base is at the origin;
# the table lies in front of it along -y (larger |y| is farther from the robot), x is left and
# right, z is up with the table top at z = 0. An object's pose is the pose of its own frame:
# the origin at the object's centre of volume, the axes those of the object lying in its
# natural resting orientation (z up). A resting object therefore has roll = pitch = 0 and
# z = obj.bottom_offset.
#
# Skills (the actions gen_plan returns):
#   Action("pick", [name, grasp])          grasp the object `name` ("object_1") from above.
#                                          `grasp` is a RavenGrasp: the gripper pose in the
#                                          object's frame (see GraspSampler).
#   Action("place", [name, grasp, pose])   put the held object `name` down so that its frame
#                                          ends at the RavenPose `pose`; `grasp` must be the
#                                          grasp it was picked with.
# Besides numbers and strings, gen_plan parameters may be grasps drawn by a GraspSampler.
# ---------------------------------------------------------------------------------------------

TABLE_BOUNDS = np.array([[-0.3, 0.3], [-0.8, -0.2], [0.0, 0.0]])
"""[[x_min, x_max], [y_min, y_max], [z_min, z_max]] of the table surface (metres)."""

TABLE_CENTER = np.array([0.0, -0.5, 0.0])
"""Centre of the table surface (metres)."""


def _ifl_rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _ifl_euler(r):
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    if abs(r[2, 0]) < 1.0 - 1e-12:
        return math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])
    return 0.0, pitch, math.atan2(-r[0, 1], r[1, 1])


class RavenPose:
    """A position (x, y, z) in metres and a fixed-axis roll-pitch-yaw orientation in radians
    (rotation R = Rz(yaw) @ Ry(pitch) @ Rx(roll)). Poses are read-only values.

    pose.point -> np.array([x, y, z])
    pose.euler -> np.array([roll, pitch, yaw])
    x, y, z, roll, pitch, yaw = pose
    a.multiply(b) -> the rigid transform a then b (b expressed in a's frame)
    """

    __slots__ = ("x", "y", "z", "roll", "pitch", "yaw")

    def __init__(self, x=0.0, y=0.0, z=0.0, roll=0.0, pitch=0.0, yaw=0.0):
        for name, value in zip(RavenPose.__slots__, (x, y, z, roll, pitch, yaw)):
            object.__setattr__(self, name, float(value))

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only; build a new one instead")

    @property
    def point(self):
        """np.array([x, y, z]) in metres (a new array on every access)."""
        return np.array([self.x, self.y, self.z])

    @property
    def euler(self):
        """np.array([roll, pitch, yaw]) in radians (a new array on every access)."""
        return np.array([self.roll, self.pitch, self.yaw])

    def multiply(self, other):
        """The composition self * other, as a RavenPose. RavenPose(z=h).multiply(p) is p moved
        up by h in the world; p.multiply(RavenPose(z=h)) moves along p's own z axis."""
        r = _ifl_rotation(self.roll, self.pitch, self.yaw)
        p = self.point + r @ other.point
        roll, pitch, yaw = _ifl_euler(r @ _ifl_rotation(other.roll, other.pitch, other.yaw))
        return RavenPose(p[0], p[1], p[2], roll, pitch, yaw)

    def __iter__(self):
        return iter((self.x, self.y, self.z, self.roll, self.pitch, self.yaw))

    def __repr__(self):
        return "[" + ", ".join(f"{v:.2f}" for v in self) + "]"

    def _ifl_pose(self):
        return (self.x, self.y, self.z, self.roll, self.pitch, self.yaw)


class RavenGrasp(RavenPose):
    """A gripper pose in an object's frame (a RavenPose). The gripper closes along its own y
    axis; a top-down grasp has its z axis pointing down (roll 0, pitch pi, or the equivalent
    roll pi, pitch 0)."""

    __slots__ = ()


class RavenObject:
    """An object on the table: its category ("banana", "strawberry", "potted_meat_can",
    "apple", "pear", "power_drill"), a colour name, and its RavenPose. Read-only.

    obj.name           the key in RavenBelief.objects ("object_2")
    obj.extent         np.array([x, y, z]) size of the object along its own axes (metres)
    obj.bottom_offset  height of the object's frame above its lowest point (metres): resting on
                       the table (or on a flat top) its pose.z is the support height + this
    obj.top_offset     height of its highest point above its frame (metres, resting upright)
    """

    __slots__ = ("name", "category", "color", "pose", "extent", "bottom_offset", "top_offset")

    def __init__(self, category, color, pose, name="", extent=(0.0, 0.0, 0.0),
                 bottom_offset=0.0, top_offset=0.0):
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "category", category)
        object.__setattr__(self, "color", color)
        object.__setattr__(self, "pose", pose)
        object.__setattr__(self, "extent", tuple(float(v) for v in extent))
        object.__setattr__(self, "bottom_offset", float(bottom_offset))
        object.__setattr__(self, "top_offset", float(top_offset))

    def __getattribute__(self, name):
        value = object.__getattribute__(self, name)
        return np.array(value) if name == "extent" else value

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


class GraspSampler(Sampler):
    """Top-down grasps (RavenGrasp) for a gen_domain parameter.

    GraspSampler("object_1"): each value is a grasp of object_1 that holds it: the checker
        draws grasp positions over the object's footprint and yaw in [-pi, pi), and keeps only
        grasps where the fingers close on the object (at most 85 mm apart, nothing else between
        them), the object does not slip when lifted, and the pick works in the initial scene.
        When no such grasp exists the sample fails with "Infeasible grasp" at the step that
        uses it. Use a separate GraspSampler (and parameter) for each object you pick.
    GraspSampler(): a grasp for no object in particular: x and y uniform in [-0.04, 0.04]
        about the centre, not checked; often holds nothing.
    """

    __slots__ = ("object_name",)

    def __init__(self, object_name=None):
        if object_name is not None:
            if not isinstance(object_name, str):
                raise TypeError("GraspSampler(object_name) takes the object's name as a string, "
                                f"such as \"object_1\", not {type(object_name).__name__}")
            if _ifl_object_names and object_name not in _ifl_object_names:
                raise ValueError(f"GraspSampler: no object named {object_name!r}; the objects "
                                 f"are {', '.join(_ifl_object_names)}")
        self.object_name = object_name

    def sample(self):
        """A grasp drawn as GraspSampler() draws it (unchecked), from the checker's stream.
        The values gen_plan receives through gen_domain are drawn by the checker instead."""
        return RavenGrasp(_ifl_uniform(-0.04, 0.04), _ifl_uniform(-0.04, 0.04), 0.005,
                          0.0, math.pi, _ifl_uniform(-math.pi, math.pi))

    def _ifl_describe(self):
        if self.object_name is None:
            return {"kind": "grasp"}
        return {"kind": "grasp", "object": self.object_name}

    def __repr__(self):
        return "GraspSampler()" if self.object_name is None else f"GraspSampler({self.object_name!r})"


# ---- runtime hooks (not for plan programs) ---------------------------------------------------
from types import MappingProxyType as _ifl_mapping

_ifl_object_names = []


def _ifl_initial(state):
    _ifl_object_names[:] = [o["name"] for o in state["objects"]]
    return RavenBelief(
        (o["name"], RavenObject(o["category"], o["color"], RavenPose(*o["pose"]), o["name"],
                                o["extent"], o["bottom_offset"], o["top_offset"]))
        for o in state["objects"])


def _ifl_pose_from_host(values):
    # The only pose values the host passes to gen_plan are GraspSampler draws.
    return RavenGrasp(*values)
