#include "core/skin/skinning_method.hpp"

#include "core/anim/pose.hpp"
#include "core/names.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/centres_of_rotation_skinning.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/fast_skinning.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/skin/skinning_inputs.hpp"

namespace skinlab {

namespace {

const std::int32_t* joints_of(const SkinningInputs& in, std::size_t v) { return &in.joints[v * kMaxInfluences]; }
const float* weights_of(const SkinningInputs& in, std::size_t v) { return &in.weights[v * kMaxInfluences]; }

// Each method's CPU entries: its job over every point, and one point by its scalar
// arithmetic.

// lbs: the optimized job (SIMD, over the pool); the scalar LinearBlendSkinningJob
// is the reference the tests hold it to.
bool linear_blend(const SkinningInputs& in) {
  FastSkinningJob job;
  set_spans(job, in);
  job.skinning_matrices = in.skinning_matrices;
  job.pool = in.pool;
  return job.run();
}

glm::vec3 linear_blend_point(const SkinningInputs& in, std::size_t v) {
  return skin_vertex(joints_of(in, v), weights_of(in, v), in.skinning_matrices, in.rest_positions[v]);
}

bool dual_quaternion(const SkinningInputs& in) {
  DualQuaternionSkinningJob job;
  set_spans(job, in);
  job.dual_quaternions = in.dual_quaternions;
  return job.run();
}

glm::vec3 dual_quaternion_point(const SkinningInputs& in, std::size_t v) {
  float scale = 1.0f;
  const DualQuaternion blend = blend_dual_quaternions(joints_of(in, v), weights_of(in, v), in.dual_quaternions, &scale);
  return transform_point(blend, scale * in.rest_positions[v]);
}

bool centres_of_rotation(const SkinningInputs& in) {
  CentresOfRotationSkinningJob job;
  set_spans(job, in);
  job.centres = in.centres;
  job.dual_quaternions = in.dual_quaternions;
  job.skinning_matrices = in.skinning_matrices;
  return job.run();
}

glm::vec3 centres_of_rotation_point(const SkinningInputs& in, std::size_t v) {
  glm::quat rotation;
  return centre_of_rotation_point(joints_of(in, v), weights_of(in, v), in.rest_positions[v], in.centres[v],
                                  in.dual_quaternions, in.skinning_matrices, rotation);
}

// The table, one row per method in the enum's order.
constexpr SkinningMethodInfo kTable[] = {
    {SkinningMethod::linear_blend,
     "lbs",
     "LBS",
     "linear blend",
     "linear blend skinning",
     {0.86f, 0.18f, 0.16f},
     {.matrices = true},
     linear_blend,
     linear_blend_point,
     "skin_lbs.glsl"},
    {SkinningMethod::dual_quaternion,
     "dqs",
     "DQS",
     "dual quaternion",
     "dual quaternion skinning",
     {0.16f, 0.38f, 0.86f},
     {.dual_quaternions = true},
     dual_quaternion,
     dual_quaternion_point,
     "skin_dqs.glsl"},
    {SkinningMethod::centres_of_rotation,
     "cor",
     "CoR",
     "centres of rotation",
     "skinning with centres of rotation",
     {0.1f, 0.62f, 0.24f},
     {.matrices = true, .rotations = true, .centres = true},
     centres_of_rotation,
     centres_of_rotation_point,
     "skin_cor.glsl"},
};

constexpr bool rows_in_enum_order() {
  if (std::size(kTable) != kSkinningMethodCount) return false;
  for (std::size_t i = 0; i < kSkinningMethodCount; ++i)
    if (kTable[i].method != kSkinningMethods[i] || static_cast<std::size_t>(kSkinningMethods[i]) != i) return false;
  return true;
}
static_assert(rows_in_enum_order(), "one row per method, in the enum's order (PerMethod indexes by it)");

}  // namespace

const SkinningMethodInfo& skinning_method_info(SkinningMethod method) {
  return kTable[static_cast<std::size_t>(method)];
}

const char* skinning_method_name(SkinningMethod method) { return skinning_method_info(method).name; }

const char* skinning_method_title(SkinningMethod method) { return skinning_method_info(method).title; }

std::optional<SkinningMethod> parse_skinning_method(std::string_view name) {
  for (const SkinningMethodInfo& row : kTable)
    if (name == row.name) return row.method;
  return std::nullopt;
}

std::string skinning_method_names(std::string_view separator) {
  std::vector<std::string_view> names;
  for (const SkinningMethodInfo& row : kTable) names.push_back(row.name);
  return joined_names(names, separator);
}

std::optional<std::string> method_refusal(const Model& model, const Pose& pose, SkinningMethod method) {
  const SkinningMethodInfo& row = skinning_method_info(method);
  if (!row.needs.palette()) return std::nullopt;
  return rotation_blend_refusal(model, pose, row.refusal_subject);
}

}  // namespace skinlab
