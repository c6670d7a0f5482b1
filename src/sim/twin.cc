// The MuJoCo twin of the Arrange-Blocks and Arrange-YCB tabletops: MJCF generation, kinematic
// robot, targeted narrow-phase collision queries, settling, the pick/place primitives and the
// object-named YCB skills with their grasp test. See docs/twin.md and docs/ycb.md.
#include "sim/twin.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "core/check.h"
#include "sim/convex_hull.h"
#include "sim/ycb_objects.h"
#include "sim/ycb_shapes.h"

namespace ifl::sim {
namespace {

using Vec3Array = std::array<double, 3>;

// Physics.
constexpr double kTimestep = 0.004;          // s (PRoC3S: 1/480); see docs/twin.md
constexpr double kContactTimeConst = 0.008;  // s, solref[0] = 2 * dt, the stiffest MuJoCo allows
// solimp (dmin, dmax, width): constraint impedance 0.99 at contact, 0.995 from 1 mm
// penetration. With the 2.2 default-like (0.95, 0.99) the 5 % regularisation lets simultaneous
// contacts act as separate springs: a block dropped 2.5 cm with its centre 1 mm inside the
// edge of the block below got the landing impulse at the middle of the overlap and tipped off
// (drift 0.23, PRoC3S 0.025). dmax 0.999 is too stiff (a 4-block tower jitters apart).
constexpr std::array<double, 3> kContactImpedance = {0.99, 0.995, 0.001};
constexpr double kBlockFriction = 0.5;  // PyBullet default lateral friction
constexpr double kBowlFriction = 1.0;   // bowl.urdf
constexpr double kTableFriction = 1.0;  // pybullet_data plane
constexpr double kYcbFriction = 0.5;    // protocol §3.2, lateral
constexpr double kGravity = 9.8;
constexpr int kStackSize = 200000;  // mjtNums (1.6 MB) instead of the 11 MB default

// Gripper (protocol §2.4; docs/twin.md "Robot and gripper geometry"). The gripper base is
// tool0 * T(0,0,0.015) * Rz(-pi/2) and the tool tip lies 0.16 m beyond it along its z, so in
// the tip frame the base axes are x_base = -y_tip, y_base = x_tip, z_base = z_tip.
constexpr double kGripperBaseOffset = 0.015;
constexpr double kGripperTipOffset = 0.16;  // gripper base -> tool tip
// Finger pads as PRoC3S's PyBullet model of the Robotiq 2F-85 collides with them (the oracle's
// README, class 1): in the tip frame they sit on either side along x (the closing axis; world y
// in the top-down blocks orientation), |x| 0.041-0.052, |y| <= 0.013, from 0.011 to 0.052 above
// the tip (-z). Half extents and centre in the tip frame:
constexpr double kPadInner = 0.041;  // inner face, from the tip axis (open gripper)
constexpr double kPadOuter = 0.052;
constexpr double kPadHalfWidth = 0.013;  // across the closing axis
constexpr double kPadLow = 0.011;        // pad bottom above the tip
constexpr double kPadHigh = 0.052;       // pad top above the tip
// Palm bar (rect_prism_link, blocks gripper only): 0.02 x 0.03 x 0.03 m at 0.09 along the
// gripper base z, i.e. 0.055-0.085 above the tip; half extents in the gripper-base frame.
constexpr Vec3Array kPalmHalf = {0.010, 0.015, 0.015};
constexpr double kPalmZ = 0.09;
// Wrist links (mesh AABBs of protocol §2.3 as boxes), in the link frames of ur5e.h.
constexpr Vec3Array kWrist2Half = {0.0395, 0.055, 0.0425};
constexpr Vec3Array kWrist2Centre = {0.0, 0.0, 0.100};  // around the wrist_3 joint origin
constexpr Vec3Array kWrist3Half = {0.0375, 0.023, 0.041};
constexpr Vec3Array kWrist3Centre = {0.0, 0.0823 - 0.023, 0.0};  // up to the tool0 flange

// Bowl (protocol §2.5, the oracle's README class 5): the shape of PRoC3S's collision mesh
// (cup.obj scaled 1.25 x 1.25 x 0.25) from convex boxes, in the frame of the reported pose
// (the inertial frame, 2 cm above the mesh bottom). The mesh AABB there is x [-0.058, 0.057],
// y [-0.050, 0.068], z [-0.020, 0.015]: the dish is off-centre by +8.8 mm in y.
constexpr double kBowlCentreY = 0.0088;     // dish axis, from the reported position
constexpr double kBowlBottomZ = -0.020;     // mesh bottom (world z 0.010)
constexpr double kBowlFloorTopZ = -0.012;   // the floor a block rests on (world z 0.018)
constexpr double kBowlRimZ = 0.016;         // rim top (world z 0.046)
constexpr double kBowlFloorRadius = 0.035;  // flat floor, to the flats of the octagon
constexpr double kBowlRimOuter = 0.0585;    // outer rim radius (AABB half widths 0.0575, 0.059)
constexpr double kBowlWallThick = 0.005;    // along the wall normal
constexpr int kBowlWalls = 8;

// Pick/place orientation: roll 0, pitch pi, yaw pi/2 (top-down).

std::once_flag g_handler_once;

void ThrowingError(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}
void PrintingWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

void InstallHandlers() {
  std::call_once(g_handler_once, [] {
    mju_user_error = ThrowingError;
    mju_user_warning = PrintingWarning;
  });
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Num(double v) { return fmt::format("{:.17g}", v); }
std::string Vec(const Vec3& v) {
  return fmt::format("{} {} {}", Num(v.x()), Num(v.y()), Num(v.z()));
}
std::string QuatStr(const Quat& q) {
  return fmt::format("{} {} {} {}", Num(q.w()), Num(q.x()), Num(q.y()), Num(q.z()));
}
std::string RgbaStr(const Rgba& c) {
  return fmt::format("{} {} {} {}", Num(c[0]), Num(c[1]), Num(c[2]), Num(c[3]));
}
Vec3 V(const Vec3Array& a) { return Vec3(a[0], a[1], a[2]); }

bool Finite(const Pose& p) {
  return p.position.allFinite() && p.orientation.coeffs().allFinite() &&
         std::abs(p.orientation.norm() - 1.0) < 1e-6;
}

Pose GripperBase(const Pose& tool0) {
  return tool0 *
         Pose{Vec3(0, 0, kGripperBaseOffset), Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitZ()))};
}

void AppendBowlGeoms(std::string& x, const std::string& name, const Rgba& rgba) {
  const std::string common =
      fmt::format("contype=\"1\" conaffinity=\"1\" friction=\"{} 0.005 0.0001\" rgba=\"{}\"",
                  Num(kBowlFriction), RgbaStr(rgba));
  // Floor: an octagonal slab (two squares, one turned 45°) from the mesh bottom to the floor
  // top, reaching the walls' inner edge.
  const double floor_half_z = 0.5 * (kBowlFloorTopZ - kBowlBottomZ);
  const double floor_z = kBowlBottomZ + floor_half_z;
  for (int k = 0; k < 2; ++k) {
    const Quat q(Eigen::AngleAxisd(k * kPi / 4, Vec3::UnitZ()));
    x += fmt::format(
        "      <geom name=\"{}/floor{}\" type=\"box\" size=\"{} {} {}\" pos=\"0 {} {}\" "
        "quat=\"{}\" {}/>\n",
        name, k, Num(kBowlFloorRadius), Num(kBowlFloorRadius), Num(floor_half_z), Num(kBowlCentreY),
        Num(floor_z), QuatStr(q), common);
  }
  // Walls: slabs whose inner face runs from the floor edge up and out to the rim; their outer
  // top edge lies at kBowlRimOuter. Flats face ±x and ±y.
  const double z0 = kBowlFloorTopZ, z1 = kBowlRimZ;
  const double tilt0 = std::atan2(kBowlRimOuter - kBowlFloorRadius, z1 - z0);  // first guess
  const double r1 = kBowlRimOuter - kBowlWallThick * std::cos(tilt0);          // inner rim radius
  const double r0 = kBowlFloorRadius;
  const double tilt = std::atan2(r1 - r0, z1 - z0);  // from vertical, outwards
  const double half_len = 0.5 * std::hypot(r1 - r0, z1 - z0);
  const double mid_r = 0.5 * (r0 + r1);
  const double half_thick = 0.5 * kBowlWallThick;
  // Octagon side at the outer rim, a little longer so neighbouring walls overlap.
  const double half_tangent = 1.08 * kBowlRimOuter * std::tan(kPi / kBowlWalls);
  for (int i = 0; i < kBowlWalls; ++i) {
    const double theta = 2 * kPi * i / kBowlWalls;
    const Quat q = Quat(Eigen::AngleAxisd(theta, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(tilt, Vec3::UnitY()));
    // Wall centre on the slope, shifted outwards by half the thickness along the wall normal.
    const Vec3 normal = q * Vec3::UnitX();
    const Vec3 centre =
        Vec3(mid_r * std::cos(theta), kBowlCentreY + mid_r * std::sin(theta), 0.5 * (z0 + z1)) +
        half_thick * normal;
    x += fmt::format(
        "      <geom name=\"{}/wall{}\" type=\"box\" size=\"{} {} {}\" pos=\"{}\" quat=\"{}\" "
        "{}/>\n",
        name, i, Num(half_thick), Num(half_tangent), Num(half_len), Vec(centre), QuatStr(q),
        common);
  }
}

// The shape of each YCB kind present in the scene (ycb_shapes.h).
using MeshPieces = std::map<ObjectKind, std::shared_ptr<const YcbShape>>;

void AppendYcbGeoms(std::string& x, const SceneObject& o, const MeshPieces& meshes) {
  const YcbObjectInfo& info = YcbInfo(o.kind);
  const YcbShape& shape = *meshes.at(o.kind);
  const std::string name = XmlEscape(o.name);
  // The object frame is the mesh centroid (protocol §3.2): the inertial frame sits there, with
  // the documented mass and the inertia of a solid box of the shape's extents.
  const Vec3& e = shape.extents;
  const double m = info.mass;
  x += fmt::format("      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", Num(m),
                   Num(m / 12 * (e.y() * e.y() + e.z() * e.z())),
                   Num(m / 12 * (e.x() * e.x() + e.z() * e.z())),
                   Num(m / 12 * (e.x() * e.x() + e.y() * e.y())));
  const std::string common =
      fmt::format("rgba=\"{}\" friction=\"{} 0.005 0.0001\"", RgbaStr(o.rgba), Num(kYcbFriction));
  for (std::size_t k = 0; k < shape.hulls.size(); ++k) {
    x += fmt::format("      <geom name=\"{}/{}\" type=\"mesh\" mesh=\"{}/{}\" {}/>\n", name, k,
                     info.category, k, common);
  }
  for (std::size_t k = 0; k < shape.primitives.size(); ++k) {
    const YcbPiece& p = shape.primitives[k];
    if (p.shape == YcbPiece::Shape::kSphere) {
      x += fmt::format("      <geom name=\"{}/{}\" type=\"sphere\" size=\"{}\" pos=\"{}\" {}/>\n",
                       name, k, Num(p.half_extents.x()), Vec(p.position), common);
    } else {
      const Quat q(Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()));
      x += fmt::format(
          "      <geom name=\"{}/{}\" type=\"box\" size=\"{}\" pos=\"{}\" quat=\"{}\" {}/>\n", name,
          k, Vec(p.half_extents), Vec(p.position), QuatStr(q), common);
    }
  }
}

std::string GenerateMjcf(const Scene& scene, const MeshPieces& meshes) {
  std::string x;
  x += "<mujoco model=\"instructflow_twin\">\n";
  x += "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  x += fmt::format("  <size nstack=\"{}\"/>\n", kStackSize);
  x += fmt::format(
      "  <option timestep=\"{}\" gravity=\"0 0 -9.8\" cone=\"elliptic\" integrator=\"Euler\"/>\n",
      Num(kTimestep));
  x += "  <default>\n";
  x += fmt::format("    <geom condim=\"3\" solref=\"{} 1\" solimp=\"{} {} {}\"/>\n",
                   Num(kContactTimeConst), Num(kContactImpedance[0]), Num(kContactImpedance[1]),
                   Num(kContactImpedance[2]));
  x += "  </default>\n";
  if (std::any_of(meshes.begin(), meshes.end(),
                  [](const auto& m) { return m.second->from_mesh(); })) {
    x += "  <asset>\n";
    for (const auto& [kind, shape] : meshes) {
      const auto& pieces = shape->hulls;
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        std::string verts;
        for (const Vec3& v : pieces[k]) {
          verts += fmt::format("{:.6g} {:.6g} {:.6g} ", v.x(), v.y(), v.z());
        }
        x += fmt::format("    <mesh name=\"{}/{}\" vertex=\"{}\"/>\n", ObjectKindName(kind), k,
                         verts);
      }
    }
    x += "  </asset>\n";
  }
  x += "  <worldbody>\n";
  // The table: the infinite plane z = 0 (the workspace slab and the ground of PRoC3S).
  x += fmt::format(
      "    <geom name=\"table\" type=\"plane\" size=\"1 1 0.01\" rgba=\"0.2 0.2 0.2 1\" "
      "friction=\"{} 0.005 0.0001\"/>\n",
      Num(kTableFriction));
  for (const auto& f : scene.fixtures) {
    x += fmt::format(
        "    <geom name=\"fixture/{}\" type=\"box\" size=\"{}\" pos=\"{}\" quat=\"{}\" rgba=\"{}\" "
        "contype=\"{}\" conaffinity=\"{}\"/>\n",
        XmlEscape(f.name), Vec(f.half_extents), Vec(f.pose.position), QuatStr(f.pose.orientation),
        RgbaStr(f.rgba), f.collides ? 1 : 0, f.collides ? 1 : 0);
  }
  for (const auto& o : scene.objects) {
    const std::string name = XmlEscape(o.name);
    x += fmt::format("    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", name, Vec(o.pose.position),
                     QuatStr(o.pose.orientation));
    if (o.kind == ObjectKind::kBlock) {
      x += fmt::format("      <freejoint name=\"{}\"/>\n", name);
      const double h = kBlockSize / 2;
      x += fmt::format(
          "      <geom name=\"{}\" type=\"box\" size=\"{} {} {}\" mass=\"{}\" rgba=\"{}\" "
          "friction=\"{} 0.005 0.0001\"/>\n",
          name, Num(h), Num(h), Num(h), Num(kBlockMass), RgbaStr(o.rgba), Num(kBlockFriction));
    } else if (o.kind == ObjectKind::kBowl) {
      AppendBowlGeoms(x, name, o.rgba);
    } else {
      x += fmt::format("      <freejoint name=\"{}\"/>\n", name);
      AppendYcbGeoms(x, o, meshes);
    }
    x += "    </body>\n";
  }
  // The kinematic robot: mocap bodies whose geoms take no part in contact dynamics (contype 0);
  // the twin queries them against the objects with MuJoCo's narrow phase.
  const auto box = [&](const std::string& name, const Vec3Array& half, const Vec3& pos) {
    x += fmt::format(
        "      <geom name=\"{}\" type=\"box\" size=\"{}\" pos=\"{}\" contype=\"0\" "
        "conaffinity=\"0\" group=\"1\" rgba=\"0.7 0.7 0.75 1\"/>\n",
        name, Vec(V(half)), Vec(pos));
  };
  x += "    <body name=\"robot/wrist2\" mocap=\"true\">\n";
  box("robot/wrist2", kWrist2Half, V(kWrist2Centre));
  x += "    </body>\n";
  x += "    <body name=\"robot/wrist3\" mocap=\"true\">\n";
  box("robot/wrist3", kWrist3Half, V(kWrist3Centre));
  x += "    </body>\n";
  x += "    <body name=\"robot/gripper\" mocap=\"true\">\n";
  // The pads in the gripper-base frame: tip x (closing) is base y, "above the tip" is -z.
  const Vec3Array pad_half = {kPadHalfWidth, (kPadOuter - kPadInner) / 2, (kPadHigh - kPadLow) / 2};
  const double pad_y = (kPadInner + kPadOuter) / 2;
  const double pad_z = kGripperTipOffset - (kPadLow + kPadHigh) / 2;
  box("robot/left_pad", pad_half, Vec3(0, pad_y, pad_z));
  box("robot/right_pad", pad_half, Vec3(0, -pad_y, pad_z));
  box("robot/palm_bar", kPalmHalf, Vec3(0, 0, kPalmZ));
  x += "    </body>\n";
  x += "  </worldbody>\n";
  x += "</mujoco>\n";
  return x;
}

mjModel* LoadFromString(const std::string& xml, std::string& error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kFile = "twin.xml";
  if (mj_makeEmptyFileVFS(&vfs, kFile, static_cast<int>(xml.size())) != 0) {
    error = "cannot create the in-memory model file";
    return nullptr;
  }
  const int idx = mj_findFileVFS(&vfs, kFile);
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(kFile, &vfs, err, sizeof(err));
  } catch (const std::exception& e) {
    error = e.what();
  }
  mj_deleteVFS(&vfs);
  if (m == nullptr && error.empty()) error = err;
  return m;
}

double PoseDistance(const Pose& a, const Pose& b, double rot_scale) {
  return (a.position - b.position).norm() + rot_scale * AngleBetween(a.orientation, b.orientation);
}

Violation MakeViolation(ViolationKind kind, std::string message, int index,
                        std::vector<std::string> entities = {},
                        std::map<std::string, double> values = {}) {
  values["step"] = index;
  return Violation{kind, std::move(message), std::move(entities), std::move(values)};
}

}  // namespace

int ConstraintJacobian(PhysicsUse use) {
  switch (use) {
    case PhysicsUse::kPlanning:
      return mjJAC_SPARSE;
    case PhysicsUse::kExecution:
      return mjJAC_AUTO;  // what the MJCF leaves it at: the physics before sparse planning
  }
  IFL_CHECK(false, "unknown physics use {}", static_cast<int>(use));
  return mjJAC_AUTO;
}

// ---------------------------------------------------------------------------------------------
// TwinModel

Result<std::shared_ptr<const TwinModel>> TwinModel::Build(const Scene& scene,
                                                          const TwinOptions& options,
                                                          PhysicsUse use) {
  InstallHandlers();
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const std::string where = fmt::format("scene.objects[{}]", i);
    if (o.name.empty())
      return MakeError(ErrorCode::kInvalidArgument, "object without a name", where);
    if (!seen.emplace(o.name, static_cast<int>(i)).second) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("duplicate object name '{}'", o.name), where);
    }
    if (!Finite(o.pose)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("object '{}' has a non-finite or non-unit pose", o.name), where);
    }
  }
  for (std::size_t i = 0; i < scene.fixtures.size(); ++i) {
    const auto& f = scene.fixtures[i];
    if (!Finite(f.pose) || !f.half_extents.allFinite() || (f.half_extents.array() <= 0).any()) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("fixture '{}' needs a finite pose and positive half extents", f.name),
          fmt::format("scene.fixtures[{}]", i));
    }
  }
  if (!(options.settle_max_time >= 0) || !(options.drift_threshold >= 0) ||
      !(options.attach_radius >= 0) || options.settle_rest_steps < 1) {
    return MakeError(ErrorCode::kInvalidArgument, "invalid twin options");
  }

  // Every YCB object's shape, from the scene's geometry source (primitives or meshes).
  MeshPieces meshes;
  for (const auto& o : scene.objects) {
    if (!IsYcb(o.kind) || meshes.contains(o.kind)) continue;
    IFL_ASSIGN_OR_RETURN(auto shape, LoadYcbShape(scene.ycb_mesh_dir, o.kind));
    meshes.emplace(o.kind, std::move(shape));
  }
  std::shared_ptr<TwinModel> tm(new TwinModel());
  tm->scene_ = scene;
  tm->options_ = options;
  tm->mjcf_ = GenerateMjcf(scene, meshes);
  std::string error;
  tm->model_ = LoadFromString(tm->mjcf_, error);
  if (tm->model_ == nullptr) {
    return MakeError(ErrorCode::kInternal, "MuJoCo rejected the generated model: " + error);
  }
  mjModel* m = tm->model_;
  // Set after compiling, so that the compiled constants are the same for every use.
  tm->use_ = use;
  m->opt.jacobian = ConstraintJacobian(use);
  for (const auto& o : scene.objects) {
    ObjectLayout l;
    l.body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    IFL_CHECK(l.body >= 0, "body {} missing in the generated model", o.name);
    l.geom_begin = m->body_geomadr[l.body];
    l.geom_end = l.geom_begin + m->body_geomnum[l.body];
    l.mass = m->body_mass[l.body];
    if (m->body_jntnum[l.body] == 1) {
      const int j = m->body_jntadr[l.body];
      l.qpos = m->jnt_qposadr[j];
      l.qvel = m->jnt_dofadr[j];
      l.movable = true;
    }
    tm->layout_.push_back(l);
  }
  const auto geom = [&](const char* name) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    IFL_CHECK(g >= 0, "geom {} missing", name);
    return g;
  };
  tm->robot_geoms_ = {{geom("robot/left_pad"), "gripper finger"},
                      {geom("robot/right_pad"), "gripper finger"}};
  if (options.palm_bar) tm->robot_geoms_.push_back({geom("robot/palm_bar"), "gripper finger"});
  tm->robot_geoms_.push_back({geom("robot/wrist2"), "robot arm body"});
  tm->robot_geoms_.push_back({geom("robot/wrist3"), "robot arm body"});
  const auto mocap = [&](const char* name) {
    const int b = mj_name2id(m, mjOBJ_BODY, name);
    IFL_CHECK(b >= 0 && m->body_mocapid[b] >= 0, "mocap body {} missing", name);
    return m->body_mocapid[b];
  };
  tm->mocap_wrist2_ = mocap("robot/wrist2");
  tm->mocap_wrist3_ = mocap("robot/wrist3");
  tm->mocap_gripper_ = mocap("robot/gripper");
  tm->qpos_init_.assign(m->qpos0, m->qpos0 + m->nq);
  // The pieces' planes in the object (body) frame: a ray section through a convex piece is
  // one clip against them, much cheaper than MuJoCo's ray test against every hull triangle.
  tm->geom_hull_.assign(m->ngeom, -1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (!IsYcb(o.kind)) continue;
    const YcbShape& shape = *meshes.at(o.kind);
    for (std::size_t k = 0; k < shape.hulls.size(); ++k) {
      const int g = tm->layout_[i].geom_begin + static_cast<int>(k);
      IFL_CHECK(g < tm->layout_[i].geom_end && m->geom_type[g] == mjGEOM_MESH,
                "mesh geom {} of {} missing", k, o.name);
      const auto hull = ComputeHull(shape.hulls[k]);
      IFL_CHECK(hull.has_value(), "piece {} of {} has no volume", k, o.name);
      tm->geom_hull_[g] = static_cast<int>(tm->hull_planes_.size());
      tm->hull_planes_.push_back(hull->planes);
    }
  }
  return std::shared_ptr<const TwinModel>(std::move(tm));
}

TwinModel::~TwinModel() {
  if (model_ != nullptr) mj_deleteModel(model_);
}

// ---------------------------------------------------------------------------------------------
// Twin

Twin::Twin(std::shared_ptr<const TwinModel> model) : Twin(std::move(model), nullptr) {}

Twin::Twin(std::shared_ptr<const TwinModel> model, mjModel_* physics_model)
    : model_(std::move(model)), owned_model_(physics_model) {
  IFL_CHECK(model_ != nullptr, "Twin needs a model");
  m_ = owned_model_ != nullptr ? owned_model_ : model_->model_;
  data_ = mj_makeData(m_);
  IFL_CHECK(data_ != nullptr, "mj_makeData failed");
  mj_resetData(m_, data_);
  Reset();
}

Twin::~Twin() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (owned_model_ != nullptr) mj_deleteModel(owned_model_);
}

void Twin::Reset() {
  // Everything that carries over from one mj_step to the next in MuJoCo 2.2 (Euler, Newton):
  // time, positions, velocities, activations, controls, applied forces and the solver's warm
  // start. Every other mjData field is recomputed from these by the next step, so this is a
  // complete reset (the ResetLeavesNoTrace test compares a fresh Twin bit for bit), and far
  // cheaper than mj_resetData, which clears the whole arena.
  mjData* d = data_;
  const mjModel* m = m_;
  d->time = 0.0;
  std::copy(model_->qpos_init_.begin(), model_->qpos_init_.end(), d->qpos);
  std::fill(d->qvel, d->qvel + m->nv, 0.0);
  std::fill(d->qacc_warmstart, d->qacc_warmstart + m->nv, 0.0);
  std::fill(d->qacc, d->qacc + m->nv, 0.0);
  std::fill(d->qfrc_applied, d->qfrc_applied + m->nv, 0.0);
  std::fill(d->xfrc_applied, d->xfrc_applied + 6 * m->nbody, 0.0);
  std::fill(d->act, d->act + m->na, 0.0);
  std::fill(d->ctrl, d->ctrl + m->nu, 0.0);
  d->ncon = 0;
  d->nefc = 0;
  attachments_.clear();
  joints_ = kHomeJoints;
  PlaceRobot(joints_);
}

Pose Twin::ObjectPose(int object) const {
  const auto& l = model_->layout_[object];
  if (!l.movable) return model_->scene_.objects[object].pose;
  const double* q = data_->qpos + l.qpos;
  return Pose{Vec3(q[0], q[1], q[2]), Quat(q[3], q[4], q[5], q[6]).normalized()};
}

void Twin::SetObjectPose(int object, const Pose& pose) {
  const auto& l = model_->layout_[object];
  IFL_CHECK(l.movable, "only free objects can be moved");
  double* q = data_->qpos + l.qpos;
  q[0] = pose.position.x();
  q[1] = pose.position.y();
  q[2] = pose.position.z();
  q[3] = pose.orientation.w();
  q[4] = pose.orientation.x();
  q[5] = pose.orientation.y();
  q[6] = pose.orientation.z();
  std::fill(data_->qvel + l.qvel, data_->qvel + l.qvel + 6, 0.0);
}

void Twin::PlaceRobot(const Joints& q) {
  const ArmFrames f = ForwardKinematicsFrames(q);
  const auto set = [&](int id, const Pose& p) {
    double* pos = data_->mocap_pos + 3 * id;
    double* quat = data_->mocap_quat + 4 * id;
    pos[0] = p.position.x();
    pos[1] = p.position.y();
    pos[2] = p.position.z();
    quat[0] = p.orientation.w();
    quat[1] = p.orientation.x();
    quat[2] = p.orientation.y();
    quat[3] = p.orientation.z();
  };
  set(model_->mocap_wrist2_, f.wrist2);
  set(model_->mocap_wrist3_, f.wrist3);
  set(model_->mocap_gripper_, GripperBase(f.tool0));
  for (const auto& a : attachments_) SetObjectPose(a.object, f.tip * a.tip_T_obj);
}

double Twin::ObjectSpeedSq(int object, bool angular) const {
  const auto& l = model_->layout_[object];
  if (!l.movable) return 0.0;
  const double* v = data_->qvel + l.qvel + (angular ? 3 : 0);
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

void Twin::Settle() {
  const auto& opt = model_->options_;
  const int max_steps = static_cast<int>(std::ceil(opt.settle_max_time / m_->opt.timestep - 1e-9));
  const double lin_sq = opt.rest_linear_speed * opt.rest_linear_speed;
  const double ang_sq = opt.rest_angular_speed * opt.rest_angular_speed;
  const int n = static_cast<int>(model_->layout_.size());
  int at_rest = 0;
  for (int s = 0; s < max_steps; ++s) {
    mj_step(m_, data_);
    bool rest = true;
    for (int i = 0; i < n && rest; ++i) {
      rest = ObjectSpeedSq(i, false) <= lin_sq && ObjectSpeedSq(i, true) <= ang_sq;
    }
    at_rest = rest ? at_rest + 1 : 0;
    if (at_rest >= opt.settle_rest_steps) break;
  }
}

void Twin::CollectCollisions(int index, std::vector<Violation>& out) {
  const mjModel* m = m_;
  mjData* d = data_;
  mj_kinematics(m, d);  // object geoms at the current qpos, robot geoms at the mocap poses
  struct Checker {
    int geom;
    const char* name;
  };
  std::vector<Checker> checkers;
  checkers.reserve(8);
  for (const auto& c : model_->robot_geoms_) checkers.push_back({c.geom, c.checker});
  int held = -1;
  if (!attachments_.empty()) {
    held = attachments_.back().object;
    const auto& l = model_->layout_[held];
    for (int g = l.geom_begin; g < l.geom_end; ++g) checkers.push_back({g, "held object"});
  }
  const double tol = model_->options_.collision_tolerance;
  mjContact contacts[mjMAXCONPAIR];
  const int n = static_cast<int>(model_->layout_.size());
  for (int i = 0; i < n; ++i) {
    bool attached = false;
    for (const auto& a : attachments_) attached |= a.object == i;
    if (attached) continue;
    const auto& l = model_->layout_[i];
    // Deepest penetration per checker name, in the protocol's checker order.
    std::vector<std::pair<const char*, double>> hits;
    for (const auto& c : checkers) {
      double deepest = -1.0;
      for (int g = l.geom_begin; g < l.geom_end; ++g) {
        const double* pa = d->geom_xpos + 3 * c.geom;
        const double* pb = d->geom_xpos + 3 * g;
        const double dx = pa[0] - pb[0], dy = pa[1] - pb[1], dz = pa[2] - pb[2];
        const double rb = m->geom_rbound[c.geom] + m->geom_rbound[g];
        if (dx * dx + dy * dy + dz * dz > rb * rb) continue;
        int g1 = c.geom, g2 = g;
        if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
        const mjfCollision fn = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]];
        if (fn == nullptr) continue;
        const int nc = fn(m, d, contacts, g1, g2, 0.0);
        for (int k = 0; k < nc; ++k) {
          if (contacts[k].dist < -tol) deepest = std::max(deepest, -contacts[k].dist);
        }
      }
      if (deepest < 0) continue;
      auto it = std::find_if(hits.begin(), hits.end(),
                             [&](const auto& h) { return std::strcmp(h.first, c.name) == 0; });
      if (it == hits.end()) {
        hits.emplace_back(c.name, deepest);
      } else {
        it->second = std::max(it->second, deepest);
      }
    }
    const std::string& obj = model_->scene_.objects[i].name;
    for (const auto& [checker, depth] : hits) {
      std::string msg = fmt::format("{} Collision detected between {} object {}",
                                    model_->options_.log_prefix, obj, checker);
      // One violation per (object, checker) and step; keep the deepest penetration.
      auto dup = std::find_if(out.begin(), out.end(),
                              [&](const Violation& v) { return v.message == msg; });
      if (dup != out.end()) {
        dup->values["penetration"] = std::max(dup->values["penetration"], depth);
        continue;
      }
      std::vector<std::string> entities = {obj, checker};
      if (std::strcmp(checker, "held object") == 0) {
        entities.push_back(model_->scene_.objects[held].name);
      }
      out.push_back(MakeViolation(ViolationKind::kCollision, std::move(msg), index,
                                  std::move(entities), {{"penetration", depth}}));
    }
  }
}

bool Twin::MoveTo(const Pose& tip, int index, std::vector<Violation>& out) {
  std::optional<Joints> q = InverseKinematics(tip, joints_);
  double residual = 0.0;
  if (q) {
    residual = (ForwardKinematics(*q).position - tip.position).norm();
    if (residual > 1e-4) q.reset();
  }
  if (!q) {
    const Vec3 shoulder(0, 0, 0.163);
    out.push_back(MakeViolation(ViolationKind::kIkFailure, "IK Failure", index, {},
                                {{"x", tip.position.x()},
                                 {"y", tip.position.y()},
                                 {"z", tip.position.z()},
                                 {"reach", (tip.position - shoulder).norm()},
                                 {"residual", residual}}));
    return false;
  }
  if (owned_model_ != nullptr) {
    // Execution mode: interpolate in joint space with physics at every step.
    double max_delta = 0.0;
    for (int j = 0; j < 6; ++j) max_delta = std::max(max_delta, std::abs((*q)[j] - joints_[j]));
    const double speed = exec_joint_speed_ > 0 ? exec_joint_speed_ : 1.5;
    const int steps =
        std::max(1, static_cast<int>(std::ceil(max_delta / speed / m_->opt.timestep)));
    const Joints start = joints_;
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      Joints qi;
      for (int j = 0; j < 6; ++j) qi[j] = start[j] + t * ((*q)[j] - start[j]);
      PlaceRobot(qi);
      mj_step(m_, data_);
    }
  }
  joints_ = *q;
  PlaceRobot(joints_);
  return true;
}

std::vector<Violation> Twin::Pick(const Vec3& target, int index) {
  const auto& opt = model_->options_;
  std::vector<Violation> out;
  const Pose hover = TopDownTip(target + Vec3(0, 0, opt.hover_height));
  const Pose grasp = TopDownTip(target + Vec3(0, 0, opt.pick_offset));
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  if (!MoveTo(grasp, index, out)) return out;
  CollectCollisions(index, out);
  // Close: attach every free object whose centre is within the radius of the tip.
  const Pose tip = ForwardKinematics(joints_);
  for (int i = 0; i < static_cast<int>(model_->layout_.size()); ++i) {
    if (!model_->layout_[i].movable) continue;
    bool attached = false;
    for (const auto& a : attachments_) attached |= a.object == i;
    if (attached) continue;
    const Pose obj = ObjectPose(i);
    if ((obj.position - tip.position).norm() <= opt.attach_radius) {
      attachments_.push_back({i, tip.Inverse() * obj});
    }
  }
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  return out;
}

std::vector<Violation> Twin::Place(const Vec3& target, int index) {
  const auto& opt = model_->options_;
  std::vector<Violation> out;
  if (attachments_.empty()) {
    out.push_back(MakeViolation(ViolationKind::kNotHolding,
                                "Tried to place while not holding an object", index));
    return out;
  }
  const Pose hover = TopDownTip(target + Vec3(0, 0, opt.hover_height));
  const Pose release = TopDownTip(target + Vec3(0, 0, opt.place_offset));
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  if (!MoveTo(release, index, out)) return out;
  CollectCollisions(index, out);
  if (!ReleaseAndJudge(index, out)) return out;
  MoveTo(hover, index, out);  // its IK counts, but no collision check
  return out;
}

bool Twin::ReleaseAndJudge(int index, std::vector<Violation>& out) {
  const auto& opt = model_->options_;
  const int first = attachments_.front().object;
  const Pose before = ObjectPose(first);
  attachments_.clear();  // release
  Settle();
  const Pose after = ObjectPose(first);
  const double drift = PoseDistance(before, after, opt.drift_rot_scale);
  if (opt.stability_check && drift > opt.drift_threshold) {
    // As in PRoC3S (protocol §2.8), the unstable placement is the step's whole verdict: the
    // collisions found on the way down are dropped (the release is what failed).
    out.clear();
    out.push_back(MakeViolation(ViolationKind::kUnstablePlacement, "Unstable placement", index,
                                {model_->scene_.objects[first].name},
                                {{"drift", drift}, {"threshold", opt.drift_threshold}}));
    return false;
  }
  return true;
}

int Twin::ObjectIndex(const std::string& name) const {
  const auto& objects = model_->scene_.objects;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

GraspAnalysis Twin::AnalyzeGrasp(const std::string& object, const Pose& grasp) {
  const int i = ObjectIndex(object);
  IFL_CHECK(i >= 0, "unknown object {}", object);
  Pose tip = ObjectPose(i) * grasp;
  tip.position.z() += model_->options_.grasp_pick_offset;
  return AnalyzeAt(i, tip, false);
}

bool Twin::GraspHolds(const std::string& object, const Pose& grasp) {
  const int i = ObjectIndex(object);
  IFL_CHECK(i >= 0, "unknown object {}", object);
  Pose tip = ObjectPose(i) * grasp;
  tip.position.z() += model_->options_.grasp_pick_offset;
  const GraspAnalysis a = AnalyzeAt(i, tip, true);
  return a.outcome == GraspAnalysis::Outcome::kHolds && !a.reaches_past_pad;
}

GraspAnalysis Twin::AnalyzeAt(int object, const Pose& tip, bool stop_at_rejection) {
  // Rays across the pad faces. The pads close along the tip's x axis (at +-stroke/2), their
  // faces are 16 mm wide along the tip's y and reach from kPadLow to kPadHigh above the tip
  // (-z). Below, `ax` is the pad-width axis and `ay` the closing axis.
  constexpr int kRowsX = 5, kRowsZ = 7;
  constexpr double kFaceHalfWidth = 0.008, kFar = 0.3, kTouch = 0.001;
  const double half = kGripperStroke / 2;
  const mjModel* m = m_;
  mjData* d = data_;
  mj_kinematics(m, d);
  const Mat3 r = tip.Rotation();
  const Vec3 ax = r.col(1), ay = r.col(0), az = r.col(2);
  const int n = static_cast<int>(model_->layout_.size());
  struct Span {
    double lo = 1e9, hi = -1e9;
    bool hit() const { return lo <= hi; }
  };
  struct Row {
    double x, z;
    Span target;
  };
  // The rows' (x, z) in the tip frame and their origins, row-major in (x, z).
  struct RowLine {
    double x, z;
    Vec3 o;
  };
  std::array<RowLine, kRowsX * kRowsZ> lines;
  for (int ix = 0; ix < kRowsX; ++ix) {
    for (int iz = 0; iz < kRowsZ; ++iz) {
      const double x = -kFaceHalfWidth + 2 * kFaceHalfWidth * ix / (kRowsX - 1);
      const double z = -(kPadLow + (kPadHigh - kPadLow) * (iz + 0.5) / kRowsZ);
      lines[static_cast<std::size_t>(ix * kRowsZ + iz)] = {x, z, tip.position + x * ax + z * az};
    }
  }
  const auto attached = [&](int j) {
    bool held = false;
    for (const auto& at : attachments_) held |= at.object == j;
    return held;
  };
  // Object j's section on the row through o (o + t ay, |t| <= kFar), over its geoms; only
  // sections reaching between the open pads count (a part beyond a pad is not squeezed).
  const auto section = [&](int j, const Vec3& o) {
    const auto& l = model_->layout_[j];
    Span span;
    for (int g = l.geom_begin; g < l.geom_end; ++g) {
      const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
      const Vec3 rel = c - o;
      if ((rel - rel.dot(ay) * ay).norm() > m->geom_rbound[g]) continue;
      if (const int h = model_->geom_hull_[g]; h >= 0) {
        // A convex piece: clip the row against its planes in the body frame.
        const int b = m->geom_bodyid[g];
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rb(d->xmat + 9 * b);
        const Vec3 pb(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
        const Vec3 lo_o = rb.transpose() * (o - pb), lo_d = rb.transpose() * ay;
        double t0 = -kFar, t1 = kFar;
        for (const auto& pl : model_->hull_planes_[h]) {
          const double dist = pl[0] * lo_o.x() + pl[1] * lo_o.y() + pl[2] * lo_o.z() + pl[3];
          const double den = pl[0] * lo_d.x() + pl[1] * lo_d.y() + pl[2] * lo_d.z();
          if (std::abs(den) < 1e-12) {
            if (dist > 0) t0 = kFar + 1;  // parallel and outside: no section
            continue;
          }
          const double t = -dist / den;
          if (den < 0) {
            t0 = std::max(t0, t);
          } else {
            t1 = std::min(t1, t);
          }
          if (t0 > t1) break;
        }
        if (t0 > t1 || t1 <= -half || t0 >= half) continue;
        span.hi = std::max(span.hi, t1);
        span.lo = std::min(span.lo, t0);
        continue;
      }
      const auto cast = [&](const Vec3& from, const Vec3& dir) {
        const mjtNum pnt[3] = {from.x(), from.y(), from.z()};
        const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
        if (m->geom_type[g] == mjGEOM_MESH) return mj_rayMesh(m, d, g, pnt, vec);
        return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt,
                           vec, m->geom_type[g]);
      };
      const double d_plus = cast(o + kFar * ay, -ay);
      const double d_minus = cast(o - kFar * ay, ay);
      if (d_plus < 0 || d_minus < 0) continue;
      const double g_hi = kFar - d_plus, g_lo = -kFar + d_minus;
      if (g_hi <= -half || g_lo >= half) continue;
      span.hi = std::max(span.hi, g_hi);
      span.lo = std::min(span.lo, g_lo);
    }
    return span;
  };
  // The first other free object between the pads, in row order, then object order.
  const auto other_object = [&]() -> std::string {
    for (const RowLine& line : lines) {
      for (int j = 0; j < n; ++j) {
        if (j == object || attached(j)) continue;
        if (section(j, line.o).hit()) return model_->scene_.objects[j].name;
      }
    }
    return {};
  };

  GraspAnalysis a;
  std::vector<Row> rows;
  if (!attached(object)) {
    for (const RowLine& line : lines) {
      const Span s = section(object, line.o);
      if (!s.hit()) continue;
      rows.push_back({line.x, line.z, s});  // this row crosses the object
      // Too wide, or reaching past a pad, on one row already rejects the grasp.
      if (stop_at_rejection && (s.hi - s.lo > kGripperStroke || s.hi > half || s.lo < -half)) {
        a.reaches_past_pad = true;
        return a;
      }
    }
  }
  // The full analysis names the other object whatever the outcome; stopping at the first
  // rejection, the most expensive check (every other object on every row) comes last.
  if (!stop_at_rejection) a.other_object = other_object();
  if (rows.empty()) {
    a.outcome = GraspAnalysis::Outcome::kNothingBetween;
    return a;
  }
  double hi = -1e9, lo = 1e9;
  for (const Row& row : rows) {
    a.width = std::max(a.width, row.target.hi - row.target.lo);
    a.reaches_past_pad |= row.target.hi > half || row.target.lo < -half;
    hi = std::max(hi, row.target.hi);
    lo = std::min(lo, row.target.lo);
  }
  if (a.width > kGripperStroke) {
    a.outcome = GraspAnalysis::Outcome::kTooWide;
    return a;
  }
  if (!stop_at_rejection && !a.other_object.empty()) {
    a.outcome = GraspAnalysis::Outcome::kOtherObject;
    return a;
  }
  if (stop_at_rejection && a.reaches_past_pad) return a;  // rejected; outcome not decided
  // The pads close until they touch: the +x pad at the largest hi, the -x pad at the smallest
  // lo; contact points within 1 mm of the pad plane (soft pads).
  std::vector<Vec3> left, right;
  for (const Row& row : rows) {
    if (row.target.hi >= hi - kTouch) left.emplace_back(row.x, row.target.hi, row.z);
    if (row.target.lo <= lo + kTouch) right.emplace_back(row.x, row.target.lo, row.z);
  }
  const auto centroid = [](const std::vector<Vec3>& pts) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : pts) c += p;
    return Vec3(c / static_cast<double>(pts.size()));
  };
  const auto patch_radius = [&](const std::vector<Vec3>& pts) {
    const Vec3 c = centroid(pts);
    double sum = 0.0;
    for (const Vec3& p : pts) sum += std::hypot(p.x() - c.x(), p.z() - c.z());
    return std::max(model_->options_.min_torsion_radius, sum / static_cast<double>(pts.size()));
  };
  const auto& opt = model_->options_;
  const Vec3 g = 0.5 * (centroid(left) + centroid(right));  // (width, closing, z)
  const Vec3 grip = tip.position + g.x() * ax + g.y() * ay + g.z() * az;
  const int body = model_->layout_[object].body;
  const Vec3 com(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
  const double mass = model_->layout_[object].mass;
  const Vec3 weight(0, 0, -mass * kGravity);
  a.weight = mass * kGravity;
  a.torque = std::abs((com - grip).cross(weight).dot(ay));
  a.com_offset = a.weight > 0 ? a.torque / a.weight : 0.0;
  const double friction = opt.pad_friction * opt.grip_force;
  a.friction_capacity = 2 * friction;
  a.torsion_capacity = friction * (patch_radius(left) + patch_radius(right));
  a.load = std::pow(a.weight / a.friction_capacity, 2) + std::pow(a.torque / a.torsion_capacity, 2);
  a.outcome = a.load <= 1.0 ? GraspAnalysis::Outcome::kHolds : GraspAnalysis::Outcome::kUnstable;
  if (stop_at_rejection && a.outcome == GraspAnalysis::Outcome::kHolds) {
    a.other_object = other_object();
    if (!a.other_object.empty()) a.outcome = GraspAnalysis::Outcome::kOtherObject;
  }
  return a;
}

std::vector<Violation> Twin::PickObject(int object, const Pose& grasp, int index) {
  const auto& opt = model_->options_;
  const std::string& name = model_->scene_.objects[object].name;
  std::vector<Violation> out;
  if (!attachments_.empty()) {
    const std::string& held = model_->scene_.objects[attachments_.back().object].name;
    out.push_back(MakeViolation(ViolationKind::kBadArguments,
                                fmt::format("Tried to pick {} while holding {}", name, held), index,
                                {name, held}));
    return out;
  }
  // The current pose, not the initial one (protocol §7 item 10).
  const Pose obj = ObjectPose(object);
  Pose tip = obj * grasp;
  tip.position.z() += opt.grasp_pick_offset;
  Pose hover = tip;
  hover.position.z() += opt.hover_height;
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  if (!MoveTo(tip, index, out)) return out;
  std::vector<Violation> at_grasp;
  CollectCollisions(index, at_grasp);
  const GraspAnalysis a =
      model_->layout_[object].movable ? AnalyzeAt(object, tip, false) : GraspAnalysis{};
  using Outcome = GraspAnalysis::Outcome;
  const auto infeasible = [&](const char* reason, std::vector<std::string> extra = {}) {
    std::vector<std::string> entities = {name, reason};
    for (auto& e : extra) entities.push_back(std::move(e));
    out.push_back(MakeViolation(ViolationKind::kInfeasibleGrasp, "Infeasible grasp", index,
                                std::move(entities),
                                {{"width", a.width}, {"stroke", kGripperStroke}}));
  };
  if (a.outcome == Outcome::kTooWide) {
    // The pads land on the object because it is wider than the open gripper: say so instead
    // of reporting the pad-object contact as a collision.
    for (auto& v : at_grasp) {
      if (!(v.entities.size() >= 2 && v.entities[0] == name && v.entities[1] == "gripper finger"))
        out.push_back(std::move(v));
    }
    infeasible("wider than the stroke");
    return out;
  }
  for (auto& v : at_grasp) out.push_back(std::move(v));
  if (!out.empty()) return out;
  if (!model_->layout_[object].movable) {
    infeasible("fixed object");
    return out;
  }
  if (a.outcome == Outcome::kNothingBetween) {
    infeasible("nothing between the pads");
    return out;
  }
  if (a.outcome == Outcome::kOtherObject) {
    infeasible("another object between the pads", {a.other_object});
    return out;
  }
  if (a.outcome == Outcome::kUnstable) {
    out.push_back(MakeViolation(ViolationKind::kUnstableGrasp, "Unstable grasp", index, {name},
                                {{"load", a.load},
                                 {"weight", a.weight},
                                 {"torque", a.torque},
                                 {"torsion_capacity", a.torsion_capacity},
                                 {"com_offset", a.com_offset}}));
    return out;
  }
  // The grasp holds: attach whatever the pads closed on (protocol §7 item 12).
  attachments_.push_back({object, ForwardKinematics(joints_).Inverse() * obj});
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  return out;
}

std::vector<Violation> Twin::PlaceObject(int object, const Pose& grasp, const Pose& pose,
                                         int index) {
  const auto& opt = model_->options_;
  const std::string& name = model_->scene_.objects[object].name;
  std::vector<Violation> out;
  if (attachments_.empty()) {
    out.push_back(MakeViolation(ViolationKind::kNotHolding,
                                "Tried to place while not holding an object", index, {name}));
    return out;
  }
  if (attachments_.back().object != object) {
    const std::string& held = model_->scene_.objects[attachments_.back().object].name;
    out.push_back(MakeViolation(ViolationKind::kNotHolding,
                                fmt::format("Tried to place {} while holding {}", name, held),
                                index, {name, held}));
    return out;
  }
  const Pose tip = pose * grasp;
  Pose hover = tip;
  hover.position.z() += opt.hover_height;
  if (!MoveTo(hover, index, out)) return out;
  CollectCollisions(index, out);
  if (!MoveTo(tip, index, out)) return out;
  CollectCollisions(index, out);
  if (!ReleaseAndJudge(index, out)) return out;
  MoveTo(hover, index, out);  // its IK counts, but no collision check
  return out;
}

std::vector<Violation> Twin::StepObjectSkill(const Action& action, int index) {
  std::vector<Violation> out;
  const bool pick = action.name == "pick";
  const std::size_t arity = pick ? 2 : 3;
  bool ok = action.params.size() == arity;
  const std::string* name = ok ? std::get_if<std::string>(&action.params[0]) : nullptr;
  const Pose* grasp = ok ? std::get_if<Pose>(&action.params[1]) : nullptr;
  const Pose* pose = ok && !pick ? std::get_if<Pose>(&action.params[2]) : nullptr;
  ok = name != nullptr && grasp != nullptr && Finite(*grasp) && (pick || (pose && Finite(*pose)));
  if (!ok) {
    out.push_back(MakeViolation(
        ViolationKind::kBadArguments,
        fmt::format("{} expects {}, got {}", action.name,
                    pick ? "[object_name, grasp]" : "[object_name, grasp, pose]",
                    action.ToString()),
        index, {action.name}, {{"arity", static_cast<double>(action.params.size())}}));
    return out;
  }
  const int object = ObjectIndex(*name);
  if (object < 0) {
    std::string names;
    for (const auto& o : model_->scene_.objects) names += (names.empty() ? "" : ", ") + o.name;
    out.push_back(MakeViolation(
        ViolationKind::kBadArguments,
        fmt::format("{}: unknown object '{}' (objects: {})", action.name, *name, names), index,
        {action.name, *name}));
    return out;
  }
  // Table bounds (protocol §7 item 14: the YCB env has none): the pick's tip, the place's
  // target centroid.
  Vec3 p = pick ? (ObjectPose(object) * *grasp).position : pose->position;
  const auto bound = [&](const char* msg, const char* axis, double v, double b) {
    out.push_back(MakeViolation(ViolationKind::kOutOfBounds, msg, index, {axis, *name},
                                {{axis, v}, {"bound", b}}));
    return out;
  };
  if (p.x() < kTableXMin) return bound("x < TABLE_BOUNDS", "x", p.x(), kTableXMin);
  if (p.x() > kTableXMax) return bound("x > TABLE_BOUNDS", "x", p.x(), kTableXMax);
  if (p.y() < kTableYMin) return bound("y < TABLE_BOUNDS", "y", p.y(), kTableYMin);
  if (p.y() > kTableYMax) return bound("y > TABLE_BOUNDS", "y", p.y(), kTableYMax);
  return pick ? PickObject(object, *grasp, index) : PlaceObject(object, *grasp, *pose, index);
}

std::vector<Violation> Twin::Step(const Action& action, int index) {
  std::vector<Violation> out;
  if (action.name != "pick" && action.name != "place") {
    out.push_back(MakeViolation(
        ViolationKind::kUnknownAction,
        fmt::format("Unknown action '{}': this twin offers pick([x, y, z]), place([x, y, z]), "
                    "pick([object_name, grasp]) and place([object_name, grasp, pose])",
                    action.name),
        index, {action.name}));
    return out;
  }
  if (!action.params.empty() && std::holds_alternative<std::string>(action.params[0])) {
    return StepObjectSkill(action, index);
  }
  std::array<double, 3> p{};
  bool ok = action.params.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const double* v = std::get_if<double>(&action.params[i]);
    ok = v != nullptr && std::isfinite(*v);
    if (ok) p[i] = *v;
  }
  if (!ok) {
    out.push_back(MakeViolation(ViolationKind::kBadArguments,
                                fmt::format("{} expects [x, y, z] (3 finite numbers), got {}",
                                            action.name, action.ToString()),
                                index, {action.name},
                                {{"arity", static_cast<double>(action.params.size())}}));
    return out;
  }
  const double x = p[0], y = p[1], z = p[2];
  const auto bound = [&](const char* msg, const char* axis, double v, double b) {
    out.push_back(
        MakeViolation(ViolationKind::kOutOfBounds, msg, index, {axis}, {{axis, v}, {"bound", b}}));
    return out;
  };
  if (x < kTableXMin) return bound("x < TABLE_BOUNDS", "x", x, kTableXMin);
  if (x > kTableXMax) return bound("x > TABLE_BOUNDS", "x", x, kTableXMax);
  if (y < kTableYMin) return bound("y < TABLE_BOUNDS", "y", y, kTableYMin);
  if (y > kTableYMax) return bound("y > TABLE_BOUNDS", "y", y, kTableYMax);
  return action.name == "pick" ? Pick(Vec3(x, y, z), index) : Place(Vec3(x, y, z), index);
}

WorldState Twin::State() const {
  WorldState s;
  const int n = static_cast<int>(model_->layout_.size());
  s.objects.reserve(n);
  for (int i = 0; i < n; ++i) {
    ObjectState o;
    o.name = model_->scene_.objects[i].name;
    o.pose = ObjectPose(i);
    const auto& l = model_->layout_[i];
    if (l.movable) {
      const double* v = data_->qvel + l.qvel;
      o.linear_velocity = Vec3(v[0], v[1], v[2]);
      o.angular_velocity = Vec3(v[3], v[4], v[5]);
    }
    s.objects.push_back(std::move(o));
  }
  s.joints = joints_;
  if (!attachments_.empty()) s.held = model_->scene_.objects[attachments_.back().object].name;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Execution mode

ExecutionResult Execute(const TwinModel& model, const Plan& plan, const ExecutionOptions& options,
                        Rng& rng) {
  // A private model copy in which the robot's geoms take part in contact dynamics, so the
  // moving gripper and wrist push whatever they hit.
  mjModel* copy = mj_copyModel(nullptr, model.model_);
  IFL_CHECK(copy != nullptr, "mj_copyModel failed");
  copy->opt.jacobian = ConstraintJacobian(PhysicsUse::kExecution);
  for (const auto& c : model.robot_geoms_) {
    copy->geom_contype[c.geom] = 1;
    copy->geom_conaffinity[c.geom] = 1;
  }
  // Execute does not own `model`; alias it without a deleter for the Twin's shared_ptr.
  std::shared_ptr<const TwinModel> alias(std::shared_ptr<const TwinModel>(), &model);
  Twin twin(alias, copy);
  twin.exec_joint_speed_ = options.joint_speed;
  ExecutionResult result;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    Action a = plan[i];
    if (a.name == "place" && options.place_noise_stddev > 0 && a.params.size() == 3) {
      if (auto* pose = std::get_if<Pose>(&a.params[2])) {  // place [object_name, grasp, pose]
        for (int k = 0; k < 2; ++k)
          pose->position[k] += rng.Normal(0.0, options.place_noise_stddev);
      }
      for (int k = 0; k < 2; ++k) {
        if (auto* v = std::get_if<double>(&a.params[k])) {
          *v += rng.Normal(0.0, options.place_noise_stddev);
        }
      }
    }
    result.step_violations.push_back(twin.Step(a, static_cast<int>(i)));
    twin.Settle();
  }
  result.final_state = twin.State();
  return result;
}

// ---------------------------------------------------------------------------------------------
// Settling for goal checks

bool SettleResult::Touching(const std::string& a, const std::string& b) const {
  for (const auto& [x, y] : contacts) {
    if ((x == a && y == b) || (x == b && y == a)) return true;
  }
  return false;
}

Result<SettleResult> SettleState(const Scene& scene, const WorldState& state,
                                 const TwinOptions& options, double seconds) {
  Scene settled = scene;
  for (auto& o : settled.objects) {
    if (const ObjectState* s = state.Find(o.name)) o.pose = s->pose;
  }
  TwinOptions opt = options;
  opt.settle_max_time = seconds;
  IFL_ASSIGN_OR_RETURN(auto model, TwinModel::Build(settled, opt, PhysicsUse::kExecution));
  Twin twin(model);
  twin.Settle();
  SettleResult r;
  r.state = twin.State();
  const mjModel* m = model->model();
  mjData* d = twin.data_;
  mj_forward(m, d);
  std::vector<int> object_of_body(m->nbody, -1);
  for (std::size_t i = 0; i < model->layout_.size(); ++i) {
    object_of_body[model->layout_[i].body] = static_cast<int>(i);
  }
  const int table = mj_name2id(m, mjOBJ_GEOM, "table");
  std::vector<std::pair<int, int>> pairs;  // object indices, -1 = table
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist > 1e-3) continue;
    const auto who = [&](int g) {
      if (g == table) return -1;
      return object_of_body[m->geom_bodyid[g]];
    };
    int a = who(con.geom1), b = who(con.geom2);
    if ((a < 0 && con.geom1 != table) || (b < 0 && con.geom2 != table) || a == b) continue;
    if (a > b) std::swap(a, b);
    if (std::find(pairs.begin(), pairs.end(), std::make_pair(a, b)) == pairs.end()) {
      pairs.emplace_back(a, b);
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) {
    const auto key = [](const auto& p) {
      return std::make_pair(std::max(p.first, p.second), std::min(p.first, p.second));
    };
    return key(x) < key(y);
  });
  for (const auto& [a, b] : pairs) {
    r.contacts.emplace_back(a < 0 ? "table" : scene.objects[a].name, scene.objects[b].name);
  }
  return r;
}

}  // namespace ifl::sim
