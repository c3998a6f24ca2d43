#include "lab/host/inner_calls.hpp"

#include <dlfcn.h>

#include "core/error.hpp"

namespace skinlab::lab_host {

LabFunctions& inner_calls() {
  static LabFunctions table = reference_functions();
  return table;
}

const LabSymbols& lab_symbols() {
  static const LabSymbols symbols = [] {
    LabSymbols s{};
    Dl_info info{};
#define SKINLAB_LAB_LOOKUP(name, question)                                                           \
  if (dladdr(reinterpret_cast<void*>(&::lab::name), &info) == 0 || info.dli_sname == nullptr)        \
    throw Error("this program does not export lab::" #name " (link it with lab/host/exports.list)"); \
  s.name = info.dli_sname;
    SKINLAB_LAB_FUNCTIONS(SKINLAB_LAB_LOOKUP)
#undef SKINLAB_LAB_LOOKUP
    return s;
  }();
  return symbols;
}

}  // namespace skinlab::lab_host

// The program's lab:: functions: each forwards to inner_calls(). The signatures are
// lab.hpp's; one that drifted would leave lab.hpp's undefined, a link error.
namespace lab {

using skinlab::lab_host::inner_calls;

mesh_skinned build_cylinder(float radius, float length, int samples_around, int samples_along) {
  return inner_calls().build_cylinder(radius, length, samples_around, samples_along);
}
skeleton_geometry cylinder_bind_pose(float length) { return inner_calls().cylinder_bind_pose(length); }
skeleton_parent_id cylinder_parent_id() { return inner_calls().cylinder_parent_id(); }
skeleton_animation cylinder_animation(float length) { return inner_calls().cylinder_animation(length); }
std::vector<vertex_weight_parameter> rigid_weights(const mesh_skinned& mesh, float length) {
  return inner_calls().rigid_weights(mesh, length);
}
std::vector<vertex_weight_parameter> linear_weights(const mesh_skinned& mesh, float length) {
  return inner_calls().linear_weights(mesh, length);
}
skeleton_geometry local_to_global(const skeleton_geometry& local, const skeleton_parent_id& parent_id) {
  return inner_calls().local_to_global(local, parent_id);
}
std::vector<glm::vec3> extract_bones(const skeleton_geometry& global, const skeleton_parent_id& parent_id) {
  return inner_calls().extract_bones(global, parent_id);
}
skeleton_geometry inversed(const skeleton_geometry& skeleton) { return inner_calls().inversed(skeleton); }
skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b) {
  return inner_calls().multiply(a, b);
}
int current_key(int elapsed_ms, int key_duration_ms, int key_count) {
  return inner_calls().current_key(elapsed_ms, key_duration_ms, key_count);
}
glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha) { return inner_calls().lerp(p1, p2, alpha); }
glm::quat slerp(const glm::quat& q1, const glm::quat& q2, float alpha) { return inner_calls().slerp(q1, q2, alpha); }
skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  return inner_calls().interpolated(a, b, alpha);
}
skeleton_geometry pose_at(const skeleton_animation& animation, const skeleton_parent_id& parent_id, int key,
                          float alpha) {
  return inner_calls().pose_at(animation, parent_id, key, alpha);
}
skeleton_geometry binded_skeleton(const skeleton_geometry& animated_global, const skeleton_geometry& bind_global) {
  return inner_calls().binded_skeleton(animated_global, bind_global);
}
std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded) {
  return inner_calls().apply_skinning(rest, binded);
}
glm::vec3 weight_colour(const vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours) {
  return inner_calls().weight_colour(weights, joint_colours);
}

}  // namespace lab
