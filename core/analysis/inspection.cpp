#include "core/analysis/inspection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/skinning_inputs.hpp"

namespace skinlab {

namespace {

void append(std::string& out, const char* format, auto... values) {
  char line[256];
  std::snprintf(line, sizeof line, format, values...);
  out += line;
}

void append_vec3(std::string& out, const char* label, const glm::vec3& v) {
  append(out, "%s (%.4f, %.4f, %.4f)\n", label, v.x, v.y, v.z);
}

// "DQS  CPU (x, y, z)": a method's line.
void append_vec3(std::string& out, const char* method, const char* label, const glm::vec3& v) {
  append(out, "%s  %s (%.4f, %.4f, %.4f)\n", method, label, v.x, v.y, v.z);
}

}  // namespace

FrameNumbers frame_numbers(const RigidFrame& f, const glm::mat4& matrix) {
  FrameNumbers n;
  n.rotation = f.rotation;
  n.translation = f.translation;
  n.matrix = matrix;
  n.angle_degrees = rotation_angle_degrees(f.rotation);
  // q and -q are one rotation: the axis of the one with w >= 0 (angle <= 180).
  const glm::quat q = f.rotation.w < 0.0f ? -f.rotation : f.rotation;
  // The vector part's own length, not sqrt(1 - w^2): a quaternion a rounding away
  // from unit length (or an imported one that never was) still gives a unit axis.
  const glm::vec3 v(q.x, q.y, q.z);
  const float s = glm::length(v);
  if (s > 1e-6f * glm::length(q)) n.axis = v / s;
  return n;
}

void inspect_joint(const Model& model, const Pose& pose, int joint, JointReport& r) {
  const auto k = static_cast<std::size_t>(joint);
  r.joint = joint;
  r.compared = false;
  r.name.assign(model.skeleton.names[k]);  // assign: the report's own storage, reused
  r.parent = model.skeleton.parents[k];
  if (r.parent >= 0) r.parent_name.assign(model.skeleton.names[static_cast<std::size_t>(r.parent)]);
  else r.parent_name.clear();
  const RigidFrame bind = model.bind_global[k];
  const RigidFrame inverse_bind = inverse(bind);
  const RigidFrame skinning = pose.global[k] * inverse_bind;
  // A scaled model's matrices carry its scales, as finish_pose composes them:
  // L_j = T R S (its local scale), G_j = G_parent L_j, B_j = (B_j^-1)^-1.
  const bool scaled = model.has_scale && k < pose.global_matrix.size() && k < pose.scale.size();
  glm::mat4 local = to_mat4(pose.local[k]);
  if (scaled) {
    local[0] *= pose.scale[k].x;
    local[1] *= pose.scale[k].y;
    local[2] *= pose.scale[k].z;
  }
  r.local = frame_numbers(pose.local[k], local);
  r.global = frame_numbers(pose.global[k], scaled ? pose.global_matrix[k] : to_mat4(pose.global[k]));
  r.bind = frame_numbers(bind, scaled ? glm::inverse(model.inverse_bind[k]) : to_mat4(bind));
  r.inverse_bind = frame_numbers(inverse_bind, model.inverse_bind[k]);
  r.skinning = frame_numbers(skinning, pose.skinning[k]);
  // The pose's own palette; for a pose dual quaternions cannot skin, this joint's
  // S_j (scale and all where it has a uniform one) on its own.
  if (pose.dual_quaternions_valid && k < pose.dual_quaternions.size())
    r.skinning_dual_quaternion = pose.dual_quaternions[k];
  else
    r.skinning_dual_quaternion = scaled && why_not_similarity(pose.skinning[k]) == std::nullopt
                                     ? similarity_dual_quaternion(pose.skinning[k])
                                     : to_dual_quaternion(skinning);
  r.skinning_scale = scale_of(r.skinning_dual_quaternion);
}

JointReport inspect_joint(const Model& model, const Pose& pose, int joint) {
  JointReport r;
  inspect_joint(model, pose, joint, r);
  return r;
}

void inspect_vertex(const Model& model, const Pose& pose, std::size_t v, VertexReport& r,
                    std::span<const glm::vec3> centres) {
  r.vertex = v;
  r.compared = false;
  r.rest = model.mesh.positions[v];
  r.palette_valid = pose.dual_quaternions_valid;
  r.has_centre = v < centres.size();
  r.centre = r.has_centre ? centres[v] : glm::vec3(0.0f);
  const std::int32_t* joints = &model.weights.joints[v * kMaxInfluences];
  const float* weights = &model.weights.weights[v * kMaxInfluences];
  // Resized, not cleared and refilled: the same vertex keeps its influences' names' storage.
  std::size_t count = 0;
  for (int i = 0; i < kMaxInfluences; ++i) count += weights[i] != 0.0f;
  r.influences.resize(count);
  std::size_t k = 0;
  for (int i = 0; i < kMaxInfluences; ++i) {
    if (weights[i] == 0.0f) continue;
    InfluenceNumbers& n = r.influences[k++];
    n.joint = joints[i];
    n.name.assign(model.skeleton.names[static_cast<std::size_t>(n.joint)]);
    n.weight = weights[i];
    n.transformed = glm::vec3(pose.skinning[static_cast<std::size_t>(n.joint)] * glm::vec4(r.rest, 1.0f));
  }
  SkinningInputs in;
  in.rest_positions = model.mesh.positions;
  in.joints = model.weights.joints;
  in.weights = model.weights.weights;
  in.skinning_matrices = pose.skinning;
  in.dual_quaternions = pose.dual_quaternions;
  in.centres = centres;
  for (const SkinningMethod method : kSkinningMethods) {
    const SkinningMethodInfo& row = skinning_method_info(method);
    MethodPosition& p = r.methods[method];
    p = MethodPosition{};
    p.valid = (!row.needs.palette() || r.palette_valid) && (!row.needs.centres || r.has_centre);
    if (p.valid) p.cpu = row.skin_point(in, v);
  }
}

glm::vec3 reported_position(const VertexReport& r, SkinningMethod method) {
  const MethodPosition& p = r.methods[method];
  return p.valid ? p.cpu : r.methods[SkinningMethod::linear_blend].cpu;
}

VertexReport inspect_vertex(const Model& model, const Pose& pose, std::size_t v) {
  VertexReport r;
  inspect_vertex(model, pose, v, r);
  return r;
}

void compare_joint(JointReport& r, const std::array<RigidFrame, 2>& global, const std::array<RigidFrame, 2>& skinning) {
  r.compared = true;
  for (std::size_t i = 0; i < 2; ++i) {
    r.compared_global[i] = frame_numbers(global[i]);
    r.compared_skinning[i] = frame_numbers(skinning[i]);
  }
}

void compare_vertex(VertexReport& r, const std::array<glm::vec3, 2>& positions) {
  r.compared = true;
  r.compared_positions = positions;
  r.compared_distance = glm::length(positions[0] - positions[1]);
}

std::string format_frame(const char* title, const FrameNumbers& f) {
  std::string out;
  const glm::quat& q = f.rotation;
  append(out, "%s\n", title);
  append(out, "  quaternion (x, y, z, w) (%.4f, %.4f, %.4f, %.4f)\n", q.x, q.y, q.z, q.w);
  append(out, "  rotation %.3f deg about (%.4f, %.4f, %.4f)\n", f.angle_degrees, f.axis.x, f.axis.y, f.axis.z);
  append_vec3(out, "  translation", f.translation);
  for (int r = 0; r < 4; ++r)
    append(out, "  | %9.4f %9.4f %9.4f %9.4f |\n", f.matrix[0][r], f.matrix[1][r], f.matrix[2][r], f.matrix[3][r]);
  return out;
}

std::string format_joint(const JointReport& r) {
  std::string out;
  append(out, "joint %d %s, parent %d %s\n", r.joint, r.name.c_str(), r.parent,
         r.parent >= 0 ? r.parent_name.c_str() : "(root)");
  out += format_frame("local L_j (in the parent's frame)", r.local);
  out += format_frame("global G_j = G_parent L_j", r.global);
  out += format_frame("bind B_j", r.bind);
  out += format_frame("inverse bind B_j^-1", r.inverse_bind);
  out += format_frame("skinning S_j = G_j B_j^-1", r.skinning);
  const DualQuaternion& d = r.skinning_dual_quaternion;
  append(out, "  dual quaternion real (%.4f, %.4f, %.4f, %.4f) dual (%.4f, %.4f, %.4f, %.4f)\n", d.real.x, d.real.y,
         d.real.z, d.real.w, d.dual.x, d.dual.y, d.dual.z, d.dual.w);
  if (std::fabs(r.skinning_scale - 1.0f) > 1e-6f)
    append(out, "  uniform scale %.6g (the dual quaternion's size: |real|^2)\n", r.skinning_scale);
  if (r.compared) {
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string side = kComparedSides[i];
      out += format_frame((side + ": global G_j").c_str(), r.compared_global[i]);
      out += format_frame((side + ": skinning S_j").c_str(), r.compared_skinning[i]);
    }
  }
  return out;
}

std::string format_vertex(const VertexReport& r) {
  std::string out;
  append(out, "vertex %zu\n", r.vertex);
  append_vec3(out, "rest p0", r.rest);
  for (const InfluenceNumbers& n : r.influences)
    append(out, "  joint %d %s  w %.4f  S_j p0 (%.4f, %.4f, %.4f)\n", n.joint, n.name.c_str(), n.weight,
           n.transformed.x, n.transformed.y, n.transformed.z);
  for (const SkinningMethod method : kSkinningMethods) {
    const SkinningMethodInfo& row = skinning_method_info(method);
    const char* name = row.abbreviation;
    const MethodPosition& p = r.methods[method];
    if (!p.valid) {
      // A method short of its centre (not computed yet) says nothing.
      if (row.needs.palette() && !r.palette_valid) append(out, "%s  not available: the joints are not rigid\n", name);
      continue;
    }
    if (row.needs.centres) append_vec3(out, name, "centre p*", r.centre);
    // The linear blend's by the lab sheet's formula (inspect's weighted_sum).
    append_vec3(out, name, method == SkinningMethod::linear_blend ? "sum w_j S_j p0" : "CPU", p.cpu);
    if (p.has_gpu) {
      append_vec3(out, name, "GPU drew", p.gpu);
      append(out, "%s  |GPU - CPU| %.3g\n", name, glm::length(p.gpu - p.cpu));
    }
  }
  if (r.compared) {
    for (std::size_t i = 0; i < 2; ++i) append_vec3(out, kComparedSides[i], "skinned", r.compared_positions[i]);
    append(out, "|%s - %s| %.6g\n", kComparedSides[0], kComparedSides[1], r.compared_distance);
  }
  return out;
}

}  // namespace skinlab
