#include "core/skin/dual_quaternion_skinning.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/skinning_spans.hpp"

namespace skinlab {

void skinning_dual_quaternions(std::span<const RigidFrame> global, std::span<const RigidFrame> bind_global,
                               std::span<DualQuaternion> out) {
  assert(global.size() == bind_global.size() && global.size() == out.size());
  for (std::size_t j = 0; j < global.size(); ++j) out[j] = to_dual_quaternion(global[j] * inverse(bind_global[j]));
}

DualQuaternion similarity_dual_quaternion(const glm::mat4& m) {
  const glm::mat3 linear(m);
  const float s = (glm::length(linear[0]) + glm::length(linear[1]) + glm::length(linear[2])) / 3.0f;
  const glm::quat q = glm::normalize(glm::quat_cast(linear / s));
  return with_scale(to_dual_quaternion(RigidFrame{q, glm::vec3(m[3])}), s);
}

void skinning_dual_quaternions(const Model& model, const Pose& pose, std::span<DualQuaternion> out) {
  if (!model.has_scale) {
    skinning_dual_quaternions(pose.global, model.bind_global, out);
    return;
  }
  // T_j and B_j carry scales the frames leave out: S_j itself, scale and all.
  assert(pose.skinning.size() == out.size());
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = similarity_dual_quaternion(pose.skinning[j]);
}

DualQuaternion blend_dual_quaternions(const std::int32_t* joints, const float* weights,
                                      std::span<const DualQuaternion> dual_quaternions, float* scale) {
  int pivot = 0;
  for (int i = 1; i < kMaxInfluences; ++i)
    if (weights[i] > weights[pivot]) pivot = i;
  const glm::quat& pivot_real = dual_quaternions[static_cast<std::size_t>(joints[pivot])].real;
  DualQuaternion b{glm::quat(0.0f, 0.0f, 0.0f, 0.0f), glm::quat(0.0f, 0.0f, 0.0f, 0.0f)};
  float s = 0.0f;
  for (int i = 0; i < kMaxInfluences; ++i) {
    if (weights[i] == 0.0f) continue;
    const DualQuaternion& scaled = dual_quaternions[static_cast<std::size_t>(joints[i])];
    const DualQuaternion d = without_scale(scaled);
    s += weights[i] * scale_of(scaled);
    const float w = opposite_hemisphere(glm::dot(d.real, pivot_real)) ? -weights[i] : weights[i];
    b.real += w * d.real;
    b.dual += w * d.dual;
  }
  if (scale != nullptr) *scale = s;
  return normalize(b);
}

bool DualQuaternionSkinningJob::validate() const { return skinning_job_valid(*this, dual_quaternions.size()); }

bool DualQuaternionSkinningJob::run() const {
  const bool with_normals = !normals.empty();
  return run_per_vertex(*this, [&](std::size_t v, const std::int32_t* joint, const float* weight) {
    float scale = 1.0f;
    const DualQuaternion b = blend_dual_quaternions(joint, weight, dual_quaternions, &scale);
    positions[v] = transform_point(b, scale * rest_positions[v]);
    if (with_normals) normals[v] = transform_vector(b, rest_normals[v]);
  });
}

namespace {

// What why_not_rigid and why_not_similarity share: the shape of the linear part
// (tolerance relative to the axes' length) and the bottom row. The defect alone
// (no text, nothing allocated), and its text.
enum class Defect { none, not_finite, zero_scale, non_uniform_scale, scale, shear, reflection, not_affine };

Defect scaled_rotation_defect(const glm::mat4& m, float tolerance, bool unit_axes) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const float l0 = glm::length(c0), l1 = glm::length(c1), l2 = glm::length(c2);
  if (!std::isfinite(l0 + l1 + l2)) return Defect::not_finite;
  const float lo = std::fmin(l0, std::fmin(l1, l2)), hi = std::fmax(l0, std::fmax(l1, l2));
  if (!(lo > 0.0f)) return Defect::zero_scale;
  const float unit = unit_axes ? 1.0f : hi;  // what the tolerance is relative to
  if (hi - lo > tolerance * unit) return Defect::non_uniform_scale;
  if (unit_axes && (std::fabs(hi - 1.0f) > tolerance || std::fabs(lo - 1.0f) > tolerance)) return Defect::scale;
  const float shear =
      std::fmax(std::fabs(glm::dot(c0, c1)), std::fmax(std::fabs(glm::dot(c1, c2)), std::fabs(glm::dot(c2, c0))));
  if (shear > tolerance * unit * unit) return Defect::shear;
  if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) return Defect::reflection;
  if (std::fabs(m[0][3]) + std::fabs(m[1][3]) + std::fabs(m[2][3]) > tolerance || std::fabs(m[3][3] - 1.0f) > tolerance)
    return Defect::not_affine;
  return Defect::none;
}

std::optional<std::string> why_not_scaled_rotation(const glm::mat4& m, float tolerance, bool unit_axes) {
  const auto lengths = [&] {
    char text[96];
    std::snprintf(text, sizeof text, " (axis lengths %.4g, %.4g, %.4g)", glm::length(glm::vec3(m[0])),
                  glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2])));
    return std::string(text);
  };
  switch (scaled_rotation_defect(m, tolerance, unit_axes)) {
    case Defect::none: return std::nullopt;
    case Defect::not_finite: return std::string("is not finite");
    case Defect::zero_scale: return "has a zero scale" + lengths();
    case Defect::non_uniform_scale: return "has a non-uniform scale" + lengths();
    case Defect::scale: return "has a scale" + lengths();
    case Defect::shear: return std::string("has a shear (axes not at right angles)");
    case Defect::reflection: return std::string("is a reflection");
    case Defect::not_affine: return std::string("is not affine");
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> why_not_rigid(const glm::mat4& m, float tolerance) {
  return why_not_scaled_rotation(m, tolerance, true);
}

std::optional<std::string> why_not_similarity(const glm::mat4& m, float tolerance) {
  return why_not_scaled_rotation(m, tolerance, false);
}

bool dual_quaternion_skinnable(const Model& model, const Pose& pose) {
  const float tolerance = 1e-4f;  // why_not_rigid's and why_not_similarity's default
  if (model.has_scale) {
    for (const glm::mat4& s : pose.skinning)
      if (scaled_rotation_defect(s, tolerance, false) != Defect::none) return false;
    return true;
  }
  for (const glm::mat4& b : model.inverse_bind)
    if (scaled_rotation_defect(b, tolerance, true) != Defect::none) return false;
  for (const glm::mat4& s : pose.skinning)
    if (scaled_rotation_defect(s, tolerance, true) != Defect::none) return false;
  return true;
}

void update_dual_quaternions(const Model& model, Pose& pose) {
  pose.dual_quaternions.resize(pose.skinning.size());
  pose.dual_quaternions_valid = dual_quaternion_skinnable(model, pose);
  if (pose.dual_quaternions_valid) skinning_dual_quaternions(model, pose, pose.dual_quaternions);
}

std::optional<std::string> dual_quaternion_refusal(const Model& model, const Pose& pose) {
  return rotation_blend_refusal(model, pose, "dual quaternion skinning");
}

std::optional<std::string> rotation_blend_refusal(const Model& model, const Pose& pose, const char* method) {
  const auto refuse = [&](std::size_t j, const char* what, const std::string& why) {
    const std::string name = j < model.skeleton.names.size() ? model.skeleton.names[j] : std::to_string(j);
    return model.name + ": joint '" + name + "' " + why + " " + what + "; " + method + " needs " +
           (model.has_scale ? "rotations with at most a uniform scale" : "rigid joint transforms") +
           " (use --method lbs)";
  };
  // A scaled model's dual quaternions come from S_j alone (skinning_dual_quaternions);
  // a rigid model's from the frames, which the inverse bind matrices must agree with.
  if (model.has_scale) {
    for (std::size_t j = 0; j < pose.skinning.size(); ++j)
      if (auto why = why_not_similarity(pose.skinning[j])) return refuse(j, "in this pose", *why);
    return std::nullopt;
  }
  for (std::size_t j = 0; j < model.inverse_bind.size(); ++j)
    if (auto why = why_not_rigid(model.inverse_bind[j])) return refuse(j, "in the bind pose", *why);
  for (std::size_t j = 0; j < pose.skinning.size(); ++j)
    if (auto why = why_not_rigid(pose.skinning[j])) return refuse(j, "in this pose", *why);
  return std::nullopt;
}

void skin_dual_quaternion(const Model& model, const Pose& pose, std::vector<DualQuaternion>& dual_quaternions,
                          std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
  if (auto why = dual_quaternion_refusal(model, pose)) throw Error(*why);
  dual_quaternions.resize(static_cast<std::size_t>(model.joint_count()));
  skinning_dual_quaternions(model, pose, dual_quaternions);
  positions.resize(model.mesh.vertex_count());
  normals.resize(model.mesh.vertex_count());
  DualQuaternionSkinningJob job;
  set_mesh_spans(job, model, positions, normals);
  job.dual_quaternions = dual_quaternions;
  job.run();
}

}  // namespace skinlab
