// The known mistakes of skinning (Q19) and of the weights' colours (Q25).
#include <algorithm>

#include "lab/grader/mistakes.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

namespace {

using ::lab::joint_frame;
using ::lab::joint_weight;
using ::lab::mesh_skinned;
using ::lab::skeleton_geometry;
namespace ref = lab_reference;

// Q19: S --------------------------------------------------------------------------

skeleton_geometry binded_inverse_first(const skeleton_geometry& t, const skeleton_geometry& b) {
  return ref::multiply(ref::inversed(b), t);
}
skeleton_geometry binded_bind_as_t(const skeleton_geometry&, const skeleton_geometry& b) {
  return ref::multiply(b, ref::inversed(b));
}
skeleton_geometry binded_inverse_forgotten(const skeleton_geometry& t, const skeleton_geometry&) { return t; }
skeleton_geometry binded_bind_not_inverted(const skeleton_geometry& t, const skeleton_geometry& b) {
  return ref::multiply(t, b);
}

// Q19: p --------------------------------------------------------------------------

// apply_skinning's sum with a wrong term for each influence (slot `i` of the
// vertex, S its joint's frame).
template <glm::vec3 (*Term)(int slot, const joint_weight& influence, const joint_frame& s, const glm::vec3& p0)>
std::vector<glm::vec3> skinned_by(const mesh_skinned& rest, const skeleton_geometry& s) {
  std::vector<glm::vec3> out;
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    glm::vec3 p(0.0f);
    int slot = 0;
    for (const joint_weight& i : rest.weights[v].influences)
      p += Term(slot++, i, s[static_cast<std::size_t>(i.joint)], rest.positions[v]);
    out.push_back(p);
  }
  return out;
}

glm::vec3 first_only(int slot, const joint_weight& i, const joint_frame& s, const glm::vec3& p0) {
  return slot == 0 ? i.weight * (s.rotation * p0 + s.translation) : glm::vec3(0.0f);
}
glm::vec3 unweighted(int, const joint_weight& i, const joint_frame& s, const glm::vec3& p0) {
  return i.weight != 0.0f ? s.rotation * p0 + s.translation : glm::vec3(0.0f);
}
glm::vec3 rotated_only(int, const joint_weight& i, const joint_frame& s, const glm::vec3& p0) {
  return i.weight * (s.rotation * p0);
}

// Q25 ----------------------------------------------------------------------------

glm::vec3 colour_first(const ::lab::vertex_weight_parameter& w, const std::vector<glm::vec3>& palette) {
  return palette[static_cast<std::size_t>(w.influences[0].joint)];
}
glm::vec3 colour_largest(const ::lab::vertex_weight_parameter& w, const std::vector<glm::vec3>& palette) {
  const auto largest =
      std::max_element(w.influences.begin(), w.influences.end(),
                       [](const joint_weight& a, const joint_weight& b) { return a.weight < b.weight; });
  return palette[static_cast<std::size_t>(largest->joint)];
}
glm::vec3 colour_unweighted(const ::lab::vertex_weight_parameter& w, const std::vector<glm::vec3>& palette) {
  glm::vec3 c(0.0f);
  for (const joint_weight& i : w.influences)
    if (i.weight != 0.0f) c += palette[static_cast<std::size_t>(i.joint)];
  return c;
}

}  // namespace

std::vector<Mistake> skinning_mistakes() {
  return {
      {"inverse_bind_first",
       "S = B^-1 T: S_j = T_j B_j^-1 takes the vertex from the bind pose first, "
       "multiply(T, inversed(B))",
       swap_in<&LabFunctions::binded_skeleton, &binded_inverse_first>},
      {"bind_pose_used_for_T",
       "S = B B^-1, the identity: T is the animated skeleton's global frames, B the bind pose's",
       swap_in<&LabFunctions::binded_skeleton, &binded_bind_as_t>},
      {"inverse_bind_forgotten", "S = T: the vertices are in the bind pose, so B^-1 first: S_j = T_j B_j^-1",
       swap_in<&LabFunctions::binded_skeleton, &binded_inverse_forgotten>},
      {"bind_not_inverted", "S = T B: the bind pose is undone, S_j = T_j B_j^-1, inversed(B) (Q17)",
       swap_in<&LabFunctions::binded_skeleton, &binded_bind_not_inverted>},
      {"first_influence_only",
       "only the first (joint, weight) pair used: p = sum over all six influences of w_i S_j p0",
       swap_in<&LabFunctions::apply_skinning, &skinned_by<first_only>>},
      {"weights_ignored", "the influences added without their weights: p = sum of w_i S_j p0",
       swap_in<&LabFunctions::apply_skinning, &skinned_by<unweighted>>},
      {"translation_dropped", "q_j p0 without t_j: S_j p0 = q_j p0 + t_j (a point moves with the translation)",
       swap_in<&LabFunctions::apply_skinning, &skinned_by<rotated_only>>},
  };
}

std::vector<Mistake> weight_colour_mistakes() {
  return {
      {"first_influence_only", "the colour of the first influence only: blend all six, sum of w_i joint_colours[j_i]",
       swap_in<&LabFunctions::weight_colour, &colour_first>},
      {"largest_influence_only", "the colour of the largest influence only: blend all six by their weights",
       swap_in<&LabFunctions::weight_colour, &colour_largest>},
      {"weights_ignored", "the colours added without their weights: sum of w_i joint_colours[j_i]",
       swap_in<&LabFunctions::weight_colour, &colour_unweighted>},
  };
}

}  // namespace skinlab::grader
