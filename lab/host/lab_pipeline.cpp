#include "lab/host/lab_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lab/host/inner_calls.hpp"

namespace skinlab::lab_host {

namespace {

constexpr const char* kNames[] = {
#define SKINLAB_LAB_NAME(name, question) #name,
    SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_NAME)
#undef SKINLAB_LAB_NAME
};
constexpr const char* kQuestions[] = {
#define SKINLAB_LAB_QUESTION(name, question) question,
    SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_QUESTION)
#undef SKINLAB_LAB_QUESTION
};

// The pipeline running now: the student's table, the states, and the channel on
// which the function being run is announced (so that a crash names it).
struct Guard {
  const LabFunctions* student = nullptr;
  FunctionStates* states = nullptr;
  ChildChannel* channel = nullptr;
  std::vector<const char*> running;  // nested calls, innermost last
};
Guard* g_guard = nullptr;

void enter(Guard& g, const char* name) {
  g.running.push_back(name);
  if (g.channel) g.channel->entering(name);
}

void leave(Guard& g) {
  g.running.pop_back();
  if (!g.channel) return;
  if (g.running.empty()) g.channel->left();
  else g.channel->entering(g.running.back());  // back in the caller
}

// One lab function, guarded: the student's while it works, else the reference's.
template <class F>
struct Guarded;
template <class R, class... A>
struct Guarded<R (*)(A...)> {
  template <R (*LabFunctions::*Field)(A...), int Id>
  static R call(A... a) {
    Guard& g = *g_guard;
    FunctionState& s = (*g.states)[Id];
    R (*mine)(A...) = g.student->*Field;
    if (!mine) {
      s.provenance = Provenance::not_started;  // a library without it
    } else if (s.provenance == Provenance::unused || s.provenance == Provenance::student) {
      enter(g, kNames[Id]);
      try {
        R r = mine(a...);
        leave(g);
        s.provenance = Provenance::student;
        return r;
      } catch (const ::lab::not_started&) {
        leave(g);
        s.provenance = Provenance::not_started;
      } catch (...) {
        leave(g);
        s.provenance = Provenance::fault;
        s.fault = "threw " + describe_current_exception() + " in " + kNames[Id];
      }
    }
    return (reference_functions().*Field)(a...);
  }
};

LabFunctions guarded_table(const LabFunctions& student) {
  LabFunctions t;
#define SKINLAB_LAB_GUARD(name, question) \
  t.name = &Guarded<decltype(t.name)>::template call<&LabFunctions::name, static_cast<int>(LabFunctionId::name)>;
  SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_GUARD)
#undef SKINLAB_LAB_GUARD
  t.skinning_vert = student.skinning_vert;
  t.skinning_vert_path = student.skinning_vert_path;
  return t;
}

// A student's answer of the wrong shape (too few positions, a joint out of range)
// would break what comes after: the function is marked faulty with `why`, and the
// caller takes the reference's answer instead. Always true for the reference's side.
class ShapeCheck {
 public:
  explicit ShapeCheck(FunctionStates* states) : states_(states) {}
  bool ok(LabFunctionId id, bool fits, const std::string& why) {
    if (fits || !states_) return true;
    FunctionState& s = (*states_)[static_cast<int>(id)];
    if (s.provenance != Provenance::student) return true;  // the reference answered it
    s.provenance = Provenance::fault;
    s.fault = std::string(kNames[static_cast<int>(id)]) + " " + why + "; the reference stands in";
    return false;
  }

 private:
  FunctionStates* states_;
};

std::string count_text(std::size_t got, const char* what, std::size_t expected) {
  return "returned " + std::to_string(got) + " " + what + " for " + std::to_string(expected);
}

bool triangles_fit(const ::lab::mesh_skinned& m) {
  for (const glm::uvec3& t : m.triangles)
    if (t.x >= m.positions.size() || t.y >= m.positions.size() || t.z >= m.positions.size()) return false;
  return !m.positions.empty() && !m.triangles.empty();
}

bool weights_fit(const std::vector<::lab::vertex_weight_parameter>& w, std::size_t vertices, std::size_t joints) {
  if (w.size() != vertices) return false;
  for (const ::lab::vertex_weight_parameter& v : w)
    for (const ::lab::joint_weight& i : v.influences)
      if (i.joint < 0 || static_cast<std::size_t>(i.joint) >= joints || !std::isfinite(i.weight)) return false;
  return true;
}

bool animation_fits(const ::lab::skeleton_animation& a, std::size_t joints) {
  if (a.empty()) return false;
  for (const ::lab::skeleton_geometry& k : a)
    if (k.size() != joints) return false;
  return true;
}

constexpr auto kCylinderJoints = static_cast<std::size_t>(kLabCylinderJoints);

// Q25's colours of a side's weights, with table `f`: the step every scene ends with.
void colour_side(const LabFunctions& f, LabScene::Side& s, const std::vector<glm::vec3>& joint_colours) {
  s.colours.resize(s.mesh.weights.size());
  for (std::size_t v = 0; v < s.colours.size(); ++v) s.colours[v] = f.weight_colour(s.mesh.weights[v], joint_colours);
}

// One side's cylinder scene with table `f` (the guarded student's, or the reference's).
LabScene::Side cylinder_side(const LabFunctions& f, const SceneRequest& r, const ::lab::mesh_skinned* on_mesh,
                             ShapeCheck check) {
  const LabFunctions& ref = reference_functions();
  LabScene::Side s;
  if (on_mesh) {
    s.mesh.positions = on_mesh->positions;
    s.mesh.triangles = on_mesh->triangles;
  } else {
    s.mesh = f.build_cylinder(r.radius, r.length, r.samples_around, r.samples_along);
    if (!check.ok(LabFunctionId::build_cylinder, triangles_fit(s.mesh),
                  "returned a mesh without vertices or triangles, or a triangle past its vertices"))
      s.mesh = ref.build_cylinder(r.radius, r.length, r.samples_around, r.samples_along);
    s.mesh.weights.clear();
  }
  s.parents = f.cylinder_parent_id();
  if (!check.ok(LabFunctionId::cylinder_parent_id,
                s.parents.size() == kCylinderJoints && s.parents[0] == -1 && s.parents[1] == 0 && s.parents[2] == 1,
                "returned parents other than -1, 0, 1"))
    s.parents = ref.cylinder_parent_id();
  s.bind_local = f.cylinder_bind_pose(r.length);
  if (!check.ok(LabFunctionId::cylinder_bind_pose, s.bind_local.size() == kCylinderJoints,
                count_text(s.bind_local.size(), "frames", kCylinderJoints) + " joints"))
    s.bind_local = ref.cylinder_bind_pose(r.length);
  s.animation = f.cylinder_animation(r.length);
  if (!check.ok(LabFunctionId::cylinder_animation, animation_fits(s.animation, kCylinderJoints),
                "returned no key, or a key without 3 frames"))
    s.animation = ref.cylinder_animation(r.length);
  const LabFunctionId weights_id = r.rigid_weights ? LabFunctionId::rigid_weights : LabFunctionId::linear_weights;
  const auto weights = r.rigid_weights ? f.rigid_weights : f.linear_weights;
  s.mesh.weights = weights(s.mesh, r.length);
  if (!check.ok(
          weights_id, weights_fit(s.mesh.weights, s.mesh.positions.size(), kCylinderJoints),
          count_text(s.mesh.weights.size(), "weights", s.mesh.positions.size()) + " vertices, or a joint out of 0..2"))
    s.mesh.weights = (r.rigid_weights ? ref.rigid_weights : ref.linear_weights)(s.mesh, r.length);
  colour_side(f, s, std::vector<glm::vec3>(r.joint_colours.begin(), r.joint_colours.end()));
  return s;
}

// One side's scene of a loaded model with table `f`: the model as it is, coloured.
LabScene::Side model_side(const LabFunctions& f, const ModelSceneRequest& r) {
  LabScene::Side s;
  s.mesh = r.mesh;
  s.bind_local = r.bind_local;
  s.parents = r.parents;
  s.animation = r.animation;
  colour_side(f, s, r.joint_colours);
  return s;
}

// One side's pose with table `f`.
// Each key is `key_ms` long.
LabPose::Side pose_side(const LabFunctions& f, const LabScene::Side& s, const PoseRequest& r, int key_ms,
                        ShapeCheck check) {
  const LabFunctions& ref = reference_functions();
  const int keys = static_cast<int>(s.animation.size());
  const std::size_t joints = s.parents.size();
  LabPose::Side p;
  // Two ends for each joint with a parent: a bone.
  const auto bone_ends =
      2 * static_cast<std::size_t>(std::count_if(s.parents.begin(), s.parents.end(), [](int q) { return q >= 0; }));
  ::lab::skeleton_geometry bind_global = f.local_to_global(s.bind_local, s.parents);
  if (!check.ok(LabFunctionId::local_to_global, bind_global.size() == joints,
                count_text(bind_global.size(), "frames", joints)))
    bind_global = ref.local_to_global(s.bind_local, s.parents);
  if (r.bind) {
    p.key = -1;
    p.global = bind_global;
  } else {
    p.key = f.current_key(r.elapsed_ms, key_ms, keys);
    if (!check.ok(LabFunctionId::current_key, p.key >= 0 && p.key < keys,
                  "returned key " + std::to_string(p.key) + " of " + std::to_string(keys)))
      p.key = ref.current_key(r.elapsed_ms, key_ms, keys);
    p.alpha = static_cast<float>(r.elapsed_ms % key_ms) / static_cast<float>(key_ms);
    p.global = f.pose_at(s.animation, s.parents, p.key, p.alpha);
    if (!check.ok(LabFunctionId::pose_at, p.global.size() == joints, count_text(p.global.size(), "frames", joints)))
      p.global = ref.pose_at(s.animation, s.parents, p.key, p.alpha);
  }
  p.binded = f.binded_skeleton(p.global, bind_global);
  if (!check.ok(LabFunctionId::binded_skeleton, p.binded.size() == joints,
                count_text(p.binded.size(), "frames", joints)))
    p.binded = ref.binded_skeleton(p.global, bind_global);
  const ::lab::skeleton_geometry& binded = p.binded;
  p.positions = f.apply_skinning(s.mesh, binded);
  if (!check.ok(LabFunctionId::apply_skinning, p.positions.size() == s.mesh.positions.size(),
                count_text(p.positions.size(), "positions", s.mesh.positions.size()) + " vertices"))
    p.positions = ref.apply_skinning(s.mesh, binded);
  p.bones = f.extract_bones(p.global, s.parents);
  if (!check.ok(LabFunctionId::extract_bones, p.bones.size() == bone_ends,
                count_text(p.bones.size(), "points", bone_ends) + " bone ends"))
    p.bones = ref.extract_bones(p.global, s.parents);
  return p;
}

}  // namespace

const char* lab_function_name(int id) { return id >= 0 && id < kLabFunctionCount ? kNames[id] : "?"; }
const char* lab_function_question(int id) { return id >= 0 && id < kLabFunctionCount ? kQuestions[id] : "?"; }
int lab_function_id(std::string_view name) {
  for (int i = 0; i < kLabFunctionCount; ++i)
    if (name == kNames[i]) return i;
  return -1;
}

namespace {
Guard g_the_guard;
LabFunctions g_guarded, g_outer_calls;
}  // namespace

LabPipeline::LabPipeline(const LabFunctions& student, FunctionStates& states, ChildChannel* channel) {
  g_the_guard = Guard{&student, &states, channel, {}};
  g_guard = &g_the_guard;
  g_guarded = guarded_table(student);
  g_outer_calls = inner_calls();
  inner_calls() = g_guarded;  // the student's calls of one lab function from another, guarded too
}

LabPipeline::~LabPipeline() {
  inner_calls() = g_outer_calls;
  g_guard = nullptr;
}

LabScene LabPipeline::scene(const SceneRequest& request) {
  LabScene s;
  s.length = request.length;
  s.serial = request.serial;
  s.student = cylinder_side(g_guarded, request, nullptr, ShapeCheck(g_the_guard.states));
  const bool own_mesh =
      (*g_the_guard.states)[static_cast<int>(LabFunctionId::build_cylinder)].provenance == Provenance::student;
  s.reference = reference_scene(request, own_mesh ? &s.student.mesh : nullptr);
  return s;
}

LabScene LabPipeline::scene(const ModelSceneRequest& request) {
  LabScene s;
  s.from_model = true;
  s.key_ms = std::max(request.key_ms, 1);
  s.serial = request.serial;
  s.student = model_side(g_guarded, request);
  s.reference = reference_scene(request);
  return s;
}

LabPose LabPipeline::pose(const LabScene& scene, const PoseRequest& request) {
  LabPose p;
  p.elapsed_ms = request.elapsed_ms;
  p.student = pose_side(g_guarded, scene.student, request, scene.key_ms, ShapeCheck(g_the_guard.states));
  p.reference = reference_pose(scene.reference, request, scene.key_ms);
  return p;
}

LabScene::Side reference_scene(const SceneRequest& request, const ::lab::mesh_skinned* on_mesh) {
  return cylinder_side(reference_functions(), request, on_mesh, ShapeCheck(nullptr));
}

std::string unfit(const ModelSceneRequest& r) {
  const std::size_t joints = r.parents.size();
  if (joints == 0) return "a model without joints";
  for (std::size_t j = 0; j < joints; ++j)
    if (r.parents[j] < -1 || r.parents[j] >= static_cast<int>(j))
      return "joint " + std::to_string(j) + "'s parent " + std::to_string(r.parents[j]) + " is not an earlier joint";
  if (r.bind_local.size() != joints)
    return std::to_string(r.bind_local.size()) + " bind frames for " + std::to_string(joints) + " joints";
  if (!animation_fits(r.animation, joints)) return "an animation without keys, or a key of another size";
  if (!triangles_fit(r.mesh)) return "a mesh without vertices or triangles, or a triangle past its vertices";
  if (!weights_fit(r.mesh.weights, r.mesh.positions.size(), joints)) return "weights that do not fit the mesh";
  if (r.joint_colours.size() != joints)
    return std::to_string(r.joint_colours.size()) + " joint colours for " + std::to_string(joints) + " joints";
  return "";
}

LabScene::Side reference_scene(const ModelSceneRequest& request) { return model_side(reference_functions(), request); }

LabPose::Side reference_pose(const LabScene::Side& scene, const PoseRequest& request, int key_ms) {
  return pose_side(reference_functions(), scene, request, std::max(key_ms, 1), ShapeCheck(nullptr));
}

// ---- Bytes ----
// Each type's fields listed once, for the writer (a const value) and the reader
// alike: both have pod(field), array(field) and string(field).

namespace {

template <class Wire, class State>
void state_fields(Wire& w, State& s) {
  w.pod(s.provenance);
  w.string(s.fault);
}

template <class Wire, class Side>
void scene_side_fields(Wire& w, Side& s) {
  w.array(s.mesh.positions);
  w.array(s.mesh.triangles);
  w.array(s.mesh.weights);
  w.array(s.colours);
  w.array(s.bind_local);
  w.array(s.parents);
  w.array(s.animation);
}

template <class Wire, class Side>
void pose_side_fields(Wire& w, Side& p) {
  w.pod(p.key);
  w.pod(p.alpha);
  w.array(p.global);
  w.array(p.binded);
  w.array(p.bones);
  w.array(p.positions);
}

template <class Wire, class Scene>
void scene_fields(Wire& w, Scene& scene) {
  w.pod(scene.length);
  w.pod(scene.from_model);
  w.pod(scene.key_ms);
  w.pod(scene.serial);
  scene_side_fields(w, scene.student);
  scene_side_fields(w, scene.reference);
}

template <class Wire, class Request>
void model_request_fields(Wire& w, Request& r) {
  w.array(r.mesh.positions);
  w.array(r.mesh.triangles);
  w.array(r.mesh.weights);
  w.array(r.bind_local);
  w.array(r.parents);
  w.array(r.animation);
  w.pod(r.key_ms);
  w.array(r.joint_colours);
  w.pod(r.serial);
}

template <class Wire, class Pose>
void pose_fields(Wire& w, Pose& pose) {
  w.pod(pose.elapsed_ms);
  pose_side_fields(w, pose.student);
  pose_side_fields(w, pose.reference);
}

}  // namespace

void write_states(WireWriter& out, const FunctionStates& states) {
  for (const FunctionState& s : states) state_fields(out, s);
}

void read_states(WireReader& in, FunctionStates& states) {
  for (FunctionState& s : states) state_fields(in, s);
}

void write_scene(WireWriter& out, const LabScene& scene) { scene_fields(out, scene); }

void read_scene(WireReader& in, LabScene& scene) {
  scene_fields(in, scene);
  scene.key_ms = std::max(scene.key_ms, 1);
}

void write_model_request(WireWriter& out, const ModelSceneRequest& request) { model_request_fields(out, request); }
void read_model_request(WireReader& in, ModelSceneRequest& request) { model_request_fields(in, request); }

void write_pose(WireWriter& out, const LabPose& pose) { pose_fields(out, pose); }
void read_pose(WireReader& in, LabPose& pose) { pose_fields(in, pose); }

}  // namespace skinlab::lab_host
