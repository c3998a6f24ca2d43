#include "lab/host/lab_pipeline.hpp"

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

constexpr std::size_t kCylinderJoints = 3;

// One side's scene with table `f` (the guarded student's, or the reference's).
LabScene::Side scene_side(const LabFunctions& f, const SceneRequest& r, const ::lab::mesh_skinned* on_mesh,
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
  const std::vector<glm::vec3> joint_colours(r.joint_colours.begin(), r.joint_colours.end());
  s.colours.resize(s.mesh.weights.size());
  for (std::size_t v = 0; v < s.colours.size(); ++v) s.colours[v] = f.weight_colour(s.mesh.weights[v], joint_colours);
  return s;
}

// One side's pose with table `f`.
LabPose::Side pose_side(const LabFunctions& f, const LabScene::Side& s, const PoseRequest& r, ShapeCheck check) {
  const LabFunctions& ref = reference_functions();
  const int keys = static_cast<int>(s.animation.size());
  LabPose::Side p;
  p.key = f.current_key(r.elapsed_ms, kLabKeyMilliseconds, keys);
  if (!check.ok(LabFunctionId::current_key, p.key >= 0 && p.key < keys,
                "returned key " + std::to_string(p.key) + " of " + std::to_string(keys)))
    p.key = ref.current_key(r.elapsed_ms, kLabKeyMilliseconds, keys);
  p.alpha = static_cast<float>(r.elapsed_ms % kLabKeyMilliseconds) / static_cast<float>(kLabKeyMilliseconds);
  const std::size_t joints = s.parents.size();
  p.global = f.pose_at(s.animation, s.parents, p.key, p.alpha);
  if (!check.ok(LabFunctionId::pose_at, p.global.size() == joints, count_text(p.global.size(), "frames", joints)))
    p.global = ref.pose_at(s.animation, s.parents, p.key, p.alpha);
  ::lab::skeleton_geometry bind_global = f.local_to_global(s.bind_local, s.parents);
  if (!check.ok(LabFunctionId::local_to_global, bind_global.size() == joints,
                count_text(bind_global.size(), "frames", joints)))
    bind_global = ref.local_to_global(s.bind_local, s.parents);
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
  if (!check.ok(LabFunctionId::extract_bones, p.bones.size() == 2 * (joints - 1),
                count_text(p.bones.size(), "points", 2 * (joints - 1)) + " bone ends"))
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
  s.student = scene_side(g_guarded, request, nullptr, ShapeCheck(g_the_guard.states));
  const bool own_mesh =
      (*g_the_guard.states)[static_cast<int>(LabFunctionId::build_cylinder)].provenance == Provenance::student;
  s.reference = reference_scene(request, own_mesh ? &s.student.mesh : nullptr);
  return s;
}

LabPose LabPipeline::pose(const LabScene& scene, const PoseRequest& request) {
  LabPose p;
  p.elapsed_ms = request.elapsed_ms;
  p.student = pose_side(g_guarded, scene.student, request, ShapeCheck(g_the_guard.states));
  p.reference = reference_pose(scene.reference, request);
  return p;
}

LabScene::Side reference_scene(const SceneRequest& request, const ::lab::mesh_skinned* on_mesh) {
  return scene_side(reference_functions(), request, on_mesh, ShapeCheck(nullptr));
}

LabPose::Side reference_pose(const LabScene::Side& scene, const PoseRequest& request) {
  return pose_side(reference_functions(), scene, request, ShapeCheck(nullptr));
}

// ---- Bytes ----

void write_states(WireWriter& out, const FunctionStates& states) {
  for (const FunctionState& s : states) {
    out.pod(s.provenance);
    out.string(s.fault);
  }
}

void read_states(WireReader& in, FunctionStates& states) {
  for (FunctionState& s : states) {
    s.provenance = in.pod<Provenance>();
    s.fault = in.string();
  }
}

namespace {

void write_side(WireWriter& out, const LabScene::Side& s) {
  out.array(s.mesh.positions);
  out.array(s.mesh.triangles);
  out.array(s.mesh.weights);
  out.array(s.colours);
  out.array(s.bind_local);
  out.array(s.parents);
  out.array(s.animation);
}

void read_side(WireReader& in, LabScene::Side& s) {
  in.array(s.mesh.positions);
  in.array(s.mesh.triangles);
  in.array(s.mesh.weights);
  in.array(s.colours);
  in.array(s.bind_local);
  in.array(s.parents);
  in.array(s.animation);
}

void write_side(WireWriter& out, const LabPose::Side& p) {
  out.pod(p.key);
  out.pod(p.alpha);
  out.array(p.global);
  out.array(p.binded);
  out.array(p.bones);
  out.array(p.positions);
}

void read_side(WireReader& in, LabPose::Side& p) {
  p.key = in.pod<std::int32_t>();
  p.alpha = in.pod<float>();
  in.array(p.global);
  in.array(p.binded);
  in.array(p.bones);
  in.array(p.positions);
}

}  // namespace

void write_scene(WireWriter& out, const LabScene& scene) {
  out.pod(scene.length);
  write_side(out, scene.student);
  write_side(out, scene.reference);
}

void read_scene(WireReader& in, LabScene& scene) {
  scene.length = in.pod<float>();
  read_side(in, scene.student);
  read_side(in, scene.reference);
}

void write_pose(WireWriter& out, const LabPose& pose) {
  out.pod(pose.elapsed_ms);
  write_side(out, pose.student);
  write_side(out, pose.reference);
}

void read_pose(WireReader& in, LabPose& pose) {
  pose.elapsed_ms = in.pod<std::int32_t>();
  read_side(in, pose.student);
  read_side(in, pose.reference);
}

}  // namespace skinlab::lab_host
