#include "render/scene_renderer.h"

#include <GL/osmesa.h>
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/check.h"

namespace ifl::render {

namespace {

struct CameraSpec {
  std::array<double, 3> lookat;
  double distance;
  double azimuth;    // degrees; 90 looks along +y
  double elevation;  // degrees; negative looks down
};

CameraSpec Spec(View view) {
  switch (view) {
    case View::kFront:
      return {{0.0, -0.48, 0.03}, 0.75, 90.0, -48.0};
    case View::kTop:
      return {{0.0, -0.5, 0.0}, 0.78, 90.0, -89.9};
  }
  IFL_CHECK(false, "unknown view");
  return {};
}

mjvCamera MakeCamera(View view) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  const CameraSpec spec = Spec(view);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = spec.lookat[i];
  cam.distance = spec.distance;
  cam.azimuth = spec.azimuth;
  cam.elevation = spec.elevation;
  return cam;
}

// A fixed light from above, in front and to the left, so that top faces are brighter than
// the sides in the front view (the headlight alone lights every face the camera sees alike).
void AddKeyLight(mjvScene& scn) {
  if (scn.nlight >= mjMAXLIGHT) return;
  mjvLight& l = scn.lights[scn.nlight++];
  std::memset(&l, 0, sizeof(l));
  const Vec3 dir = Vec3(0.35, 0.55, -1.0).normalized();
  for (int i = 0; i < 3; ++i) {
    l.dir[i] = float(dir[i]);
    l.pos[i] = float(-2.0 * dir[i]);
    l.diffuse[i] = 0.45f;
  }
  l.attenuation[0] = 1.0f;
  l.cutoff = 180.0f;
  l.directional = 1;
}

void AddMarker(mjvScene& scn, const Marker& marker) {
  if (scn.ngeom >= scn.maxgeom) return;
  mjvGeom& g = scn.geoms[scn.ngeom++];
  const mjtNum size[3] = {marker.radius, marker.radius, marker.radius};
  const mjtNum pos[3] = {marker.position.x(), marker.position.y(), marker.position.z()};
  const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  mjv_initGeom(&g, mjGEOM_SPHERE, size, pos, mat, marker.rgba.data());
  g.category = mjCAT_DECOR;
}

// OSMesa and MuJoCo's GL loader keep process-wide state: contexts are created one at a time.
std::mutex& GlMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string_view ViewName(View view) { return view == View::kFront ? "front" : "top"; }

Result<View> ParseView(std::string_view name) {
  for (View v : kViews) {
    if (ViewName(v) == name) return v;
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("unknown view '{}' (valid: front, top)", name));
}

sim::WorldState InitialState(const sim::Scene& scene) {
  sim::WorldState state;
  for (const sim::SceneObject& o : scene.objects) state.objects.push_back({o.name, o.pose});
  return state;
}

struct SceneRenderer::State {
  std::shared_ptr<const sim::TwinModel> twin;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;
  int width = 0, height = 0;
  std::map<std::string, int> qpos_of;    // movable object -> free-joint qpos address
  std::array<mjvGLCamera, 2> cameras{};  // by View

  ~State() {
    std::lock_guard lock(GlMutex());
    if (gl != nullptr) {
      OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height);
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      OSMesaDestroyContext(gl);
    }
    if (data != nullptr) mj_deleteData(data);
    if (model != nullptr) mj_deleteModel(model);
  }

  void MakeCurrent() {
    IFL_CHECK(OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height),
              "OSMesaMakeCurrent failed");
  }
};

SceneRenderer::SceneRenderer(std::unique_ptr<State> state) : s_(std::move(state)) {}
SceneRenderer::~SceneRenderer() = default;

int SceneRenderer::width() const { return s_->width; }
int SceneRenderer::height() const { return s_->height; }

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::Create(const sim::Scene& scene,
                                                             const RenderOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 4096 || options.height > 4096) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("image size {}x{}: width and height must be 16 to 4096",
                                 options.width, options.height));
  }
  IFL_ASSIGN_OR_RETURN(auto twin, sim::TwinModel::Build(scene));
  auto s = std::make_unique<State>();
  s->twin = std::move(twin);
  s->width = options.width;
  s->height = options.height;
  s->model = mj_copyModel(nullptr, s->twin->model());
  IFL_CHECK(s->model != nullptr, "mj_copyModel failed");
  mjModel* m = s->model;
  m->vis.global.offwidth = options.width;
  m->vis.global.offheight = options.height;
  m->vis.quality.offsamples = 4;
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.ambient[i] = 0.35f;
    m->vis.headlight.diffuse[i] = 0.35f;
    m->vis.headlight.specular[i] = 0.0f;
  }
  m->vis.headlight.active = 1;
  if (const int table = mj_name2id(m, mjOBJ_GEOM, "table"); table >= 0) {
    for (int i = 0; i < 4; ++i) m->geom_rgba[4 * table + i] = kTableRgba[std::size_t(i)];
    m->geom_size[3 * table] = 3.0;  // drawn to the horizon of the front view
    m->geom_size[3 * table + 1] = 3.0;
  }
  for (int g = 0; g < m->ngeom; ++g) {  // matte: no highlights that depend on the view
    if (m->geom_matid[g] < 0) continue;
    m->mat_specular[m->geom_matid[g]] = 0.0f;
  }
  for (const sim::SceneObject& o : scene.objects) {
    const int body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    IFL_CHECK(body >= 0, "body {} missing", o.name);
    if (m->body_jntnum[body] == 1) s->qpos_of[o.name] = m->jnt_qposadr[m->body_jntadr[body]];
  }
  s->data = mj_makeData(m);
  IFL_CHECK(s->data != nullptr, "mj_makeData failed");
  mjv_defaultOption(&s->option);
  s->option.geomgroup[1] = 0;  // the robot's collision boxes
  mjv_defaultScene(&s->scene);
  mjr_defaultContext(&s->context);

  std::lock_guard lock(GlMutex());
  s->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (s->gl == nullptr) {
    return MakeError(ErrorCode::kUnavailable, "OSMesa could not create a GL context");
  }
  s->gl_buffer.assign(std::size_t(options.width) * std::size_t(options.height) * 4, 0);
  s->MakeCurrent();
  mjv_makeScene(m, &s->scene, 2000);
  s->scene.flags[mjRND_SHADOW] = 0;
  s->scene.flags[mjRND_REFLECTION] = 0;
  s->scene.flags[mjRND_SKYBOX] = 0;
  mjr_makeContext(m, &s->context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &s->context);
  if (s->context.currentBuffer != mjFB_OFFSCREEN) {
    return MakeError(ErrorCode::kUnavailable, "the GL context has no offscreen buffer");
  }
  mj_kinematics(m, s->data);
  for (View v : kViews) {
    mjvCamera cam = MakeCamera(v);
    mjv_updateCamera(m, s->data, &cam, &s->scene);
    s->cameras[std::size_t(v)] = mjv_averageCamera(&s->scene.camera[0], &s->scene.camera[1]);
  }
  return std::unique_ptr<SceneRenderer>(new SceneRenderer(std::move(s)));
}

Result<Image> SceneRenderer::Render(const sim::WorldState& state, View view,
                                    std::span<const Marker> markers) {
  State& s = *s_;
  const mjModel* m = s.model;
  std::copy(m->qpos0, m->qpos0 + m->nq, s.data->qpos);
  for (const sim::ObjectState& o : state.objects) {
    if (s.twin->scene().Find(o.name) == nullptr) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("the state names object '{}', which the scene does not have", o.name));
    }
    const auto it = s.qpos_of.find(o.name);
    if (it == s.qpos_of.end()) continue;  // fixed (bowls)
    double* q = s.data->qpos + it->second;
    const Quat r = o.pose.orientation.normalized();
    q[0] = o.pose.position.x();
    q[1] = o.pose.position.y();
    q[2] = o.pose.position.z();
    q[3] = r.w();
    q[4] = r.x();
    q[5] = r.y();
    q[6] = r.z();
  }
  mj_kinematics(m, s.data);

  std::lock_guard lock(GlMutex());
  s.MakeCurrent();
  mjvCamera cam = MakeCamera(view);
  mjv_updateScene(m, s.data, &s.option, nullptr, &cam, mjCAT_ALL, &s.scene);
  AddKeyLight(s.scene);
  for (const Marker& marker : markers) AddMarker(s.scene, marker);
  const mjrRect viewport = {0, 0, s.width, s.height};
  mjr_render(viewport, &s.scene, &s.context);
  Image image{s.width, s.height, std::vector<std::uint8_t>(std::size_t(s.width) * s.height * 3)};
  std::vector<unsigned char> bottom_up(image.rgb.size());
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &s.context);
  const std::size_t row = std::size_t(s.width) * 3;
  for (int y = 0; y < s.height; ++y) {
    std::memcpy(image.rgb.data() + std::size_t(y) * row,
                bottom_up.data() + std::size_t(s.height - 1 - y) * row, row);
  }
  return image;
}

std::optional<std::array<double, 2>> SceneRenderer::Project(const Vec3& point, View view) const {
  const mjvGLCamera& c = s_->cameras[std::size_t(view)];
  const auto vec = [](const float* f) { return Vec3(double(f[0]), double(f[1]), double(f[2])); };
  const Vec3 pos = vec(c.pos);
  const Vec3 forward = vec(c.forward).normalized();
  const Vec3 up = vec(c.up).normalized();
  const double near = double(c.frustum_near), top = double(c.frustum_top);
  const double bottom = double(c.frustum_bottom), center = double(c.frustum_center);
  const Vec3 right = forward.cross(up);
  const Vec3 v = point - pos;
  const double z = v.dot(forward);
  if (z <= 0) return std::nullopt;
  // MuJoCo's frustum: the near plane spans [bottom, top] vertically and, horizontally,
  // center ± half the height times the aspect ratio.
  const double x_near = v.dot(right) / z * near;
  const double y_near = v.dot(up) / z * near;
  const double height = top - bottom;
  const double half_width = 0.5 * height * double(s_->width) / double(s_->height);
  const double column = (x_near - (center - half_width)) / (2 * half_width) * s_->width;
  const double row = (top - y_near) / height * s_->height;
  return std::array<double, 2>{column, row};
}

}  // namespace ifl::render
