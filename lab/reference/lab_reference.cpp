#include "lab/reference/lab_reference.hpp"

#include "core/math/interpolation.hpp"
#include "core/model/clip.hpp"
#include "core/model/cylinder.hpp"
#include "core/model/skeleton.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "lab/reference/lab_types.hpp"

namespace skinlab::lab_reference {

namespace {

std::vector<::lab::vertex_weight_parameter> weights_of(const ::lab::mesh_skinned& mesh, CylinderWeights mode,
                                                       float length) {
  const CylinderParams defaults;  // the band is the smooth mode's only
  return to_lab(cylinder_weights(to_core(mesh), mode, length, defaults.band));
}

}  // namespace

::lab::mesh_skinned build_cylinder(float radius, float length, int samples_around, int samples_along) {
  return to_lab(build_cylinder_mesh(radius, length, samples_around, samples_along));
}

::lab::skeleton_geometry cylinder_bind_pose(float length) { return to_lab(skinlab::cylinder_bind_pose(length)); }

::lab::skeleton_parent_id cylinder_parent_id() {
  static const std::vector<int> parents = make_cylinder(CylinderParams{}).skeleton.parents;
  return parents;
}

::lab::skeleton_animation cylinder_animation(float length) {
  const Clip clip = cylinder_bend_clip(length);
  ::lab::skeleton_animation animation;
  for (int k = 0; k < clip.key_count(); ++k) animation.push_back(to_lab(clip.key(k)));
  return animation;
}

std::vector<::lab::vertex_weight_parameter> rigid_weights(const ::lab::mesh_skinned& mesh, float length) {
  return weights_of(mesh, CylinderWeights::rigid, length);
}

std::vector<::lab::vertex_weight_parameter> linear_weights(const ::lab::mesh_skinned& mesh, float length) {
  return weights_of(mesh, CylinderWeights::linear, length);
}

::lab::skeleton_geometry local_to_global(const ::lab::skeleton_geometry& local,
                                         const ::lab::skeleton_parent_id& parent_id) {
  return to_lab(skinlab::local_to_global(parent_id, to_core(local)));
}

std::vector<glm::vec3> extract_bones(const ::lab::skeleton_geometry& global,
                                     const ::lab::skeleton_parent_id& parent_id) {
  std::vector<glm::vec3> points;
  for (const Bone& b : skinlab::extract_bones(parent_id, to_core(global))) points.insert(points.end(), {b.from, b.to});
  return points;
}

::lab::skeleton_geometry inversed(const ::lab::skeleton_geometry& skeleton) {
  return to_lab(skinlab::inverse(to_core(skeleton)));
}

::lab::skeleton_geometry multiply(const ::lab::skeleton_geometry& a, const ::lab::skeleton_geometry& b) {
  return to_lab(skinlab::multiply(to_core(a), to_core(b)));
}

int current_key(int elapsed_ms, int key_duration_ms, int key_count) {
  const double frame = static_cast<double>(elapsed_ms) / static_cast<double>(key_duration_ms);
  return locate(key_count, frame, ClipEnd::loop).key;
}

glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha) {
  return interpolate(RigidFrame{{1, 0, 0, 0}, p1}, RigidFrame{{1, 0, 0, 0}, p2}, alpha).translation;
}

glm::quat slerp(const glm::quat& q1, const glm::quat& q2, float alpha) { return slerp_shortest(q1, q2, alpha); }

::lab::skeleton_geometry interpolated(const ::lab::skeleton_geometry& a, const ::lab::skeleton_geometry& b,
                                      float alpha) {
  std::vector<RigidFrame> out(a.size());
  interpolate(to_core(a), to_core(b), alpha, out);
  return to_lab(out);
}

::lab::skeleton_geometry pose_at(const ::lab::skeleton_animation& animation, const ::lab::skeleton_parent_id& parent_id,
                                 int key, float alpha) {
  Clip clip;
  clip.joint_count = static_cast<int>(parent_id.size());
  for (const ::lab::skeleton_geometry& k : animation) {
    const std::vector<RigidFrame> frames = to_core(k);
    clip.keys.insert(clip.keys.end(), frames.begin(), frames.end());
  }
  std::vector<RigidFrame> local(parent_id.size());
  sample(clip, static_cast<double>(key) + static_cast<double>(alpha), ClipEnd::loop, local);
  return to_lab(skinlab::local_to_global(parent_id, local));
}

::lab::skeleton_geometry binded_skeleton(const ::lab::skeleton_geometry& animated_global,
                                         const ::lab::skeleton_geometry& bind_global) {
  return to_lab(skinlab::multiply(to_core(animated_global), skinlab::inverse(to_core(bind_global))));
}

std::vector<glm::vec3> apply_skinning(const ::lab::mesh_skinned& rest, const ::lab::skeleton_geometry& binded) {
  std::vector<glm::mat4> matrices;
  for (const ::lab::joint_frame& f : binded) matrices.push_back(to_mat4(to_core(f)));
  const SkinWeights weights = to_core(rest.weights);
  std::vector<glm::vec3> positions(rest.positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
    positions[v] = skin_vertex(&weights.joints[v * kMaxInfluences], &weights.weights[v * kMaxInfluences], matrices,
                               rest.positions[v]);
  return positions;
}

glm::vec3 weight_colour(const ::lab::vertex_weight_parameter& weights, const std::vector<glm::vec3>& joint_colours) {
  glm::vec3 colour(0.0f);
  for (const ::lab::joint_weight& w : weights.influences)
    colour += w.weight * joint_colours[static_cast<std::size_t>(w.joint)];
  return colour;
}

}  // namespace skinlab::lab_reference
