// The skeleton's known mistakes (Q10, Q11, Q17, Q18), each written the way a
// student would write it.
#include "lab/grader/mistakes.hpp"

namespace skinlab::grader {

namespace {

using ::lab::joint_frame;
using ::lab::skeleton_geometry;
using ::lab::skeleton_parent_id;

// Q10 ---------------------------------------------------------------------------

// local_to_global's loop with a wrong step: G_j from the parent's global and local
// frames and the joint's local one (a root's G is its L).
template <joint_frame (*Step)(const joint_frame& parent_global, const joint_frame& parent_local,
                              const joint_frame& local)>
skeleton_geometry chain(const skeleton_geometry& local, const skeleton_parent_id& parent_id) {
  skeleton_geometry global(local.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const int p = parent_id[j];
    global[j] =
        p < 0 ? local[j] : Step(global[static_cast<std::size_t>(p)], local[static_cast<std::size_t>(p)], local[j]);
  }
  return global;
}

// G_j = L_j G_p: the product the wrong way round.
joint_frame product_order(const joint_frame& g, const joint_frame&, const joint_frame& l) {
  return {l.translation + l.rotation * g.translation, l.rotation * g.rotation};
}
// t_j = t_p + t_l: the local translation added as is.
joint_frame translation_not_rotated(const joint_frame& g, const joint_frame&, const joint_frame& l) {
  return {g.translation + l.translation, g.rotation * l.rotation};
}
// G_j = L_p L_j: the parent's local frame where its global one is meant.
joint_frame parent_local(const joint_frame&, const joint_frame& pl, const joint_frame& l) {
  return {pl.translation + pl.rotation * l.translation, pl.rotation * l.rotation};
}
// t_j = t_p + q_j t_l: the translation turned by the joint's own new rotation.
joint_frame rotated_by_joint(const joint_frame& g, const joint_frame&, const joint_frame& l) {
  const glm::quat q = g.rotation * l.rotation;
  return {g.translation + q * l.translation, q};
}

// Q11 ---------------------------------------------------------------------------

// Joint j - 1 taken for j's parent: right on a chain, wrong on a tree.
std::vector<glm::vec3> bones_previous_joint(const skeleton_geometry& global, const skeleton_parent_id&) {
  std::vector<glm::vec3> bones;
  for (std::size_t j = 1; j < global.size(); ++j)
    bones.insert(bones.end(), {global[j - 1].translation, global[j].translation});
  return bones;
}

// A bone for the root too, from the origin.
std::vector<glm::vec3> bones_root_included(const skeleton_geometry& global, const skeleton_parent_id& parent_id) {
  std::vector<glm::vec3> bones;
  for (std::size_t j = 0; j < global.size(); ++j) {
    const glm::vec3 from =
        parent_id[j] < 0 ? glm::vec3(0.0f) : global[static_cast<std::size_t>(parent_id[j])].translation;
    bones.insert(bones.end(), {from, global[j].translation});
  }
  return bones;
}

// (joint, parent) instead of (parent, joint).
std::vector<glm::vec3> bones_ends_swapped(const skeleton_geometry& global, const skeleton_parent_id& parent_id) {
  std::vector<glm::vec3> bones;
  for (std::size_t j = 0; j < global.size(); ++j)
    if (parent_id[j] >= 0)
      bones.insert(bones.end(), {global[j].translation, global[static_cast<std::size_t>(parent_id[j])].translation});
  return bones;
}

// Q17 ---------------------------------------------------------------------------

template <joint_frame (*Inverse)(const joint_frame& f)>
skeleton_geometry each_joint(const skeleton_geometry& s) {
  skeleton_geometry out;
  for (const joint_frame& f : s) out.push_back(Inverse(f));
  return out;
}

joint_frame minus_t(const joint_frame& f) { return {-f.translation, glm::conjugate(f.rotation)}; }
joint_frame rotation_kept(const joint_frame& f) { return {-(glm::conjugate(f.rotation) * f.translation), f.rotation}; }
joint_frame rotated_by_q(const joint_frame& f) { return {-(f.rotation * f.translation), glm::conjugate(f.rotation)}; }
joint_frame not_negated(const joint_frame& f) {
  return {glm::conjugate(f.rotation) * f.translation, glm::conjugate(f.rotation)};
}

// Q18 ---------------------------------------------------------------------------

template <joint_frame (*Product)(const joint_frame& a, const joint_frame& b)>
skeleton_geometry each_pair(const skeleton_geometry& a, const skeleton_geometry& b) {
  skeleton_geometry out;
  for (std::size_t j = 0; j < a.size(); ++j) out.push_back(Product(a[j], b[j]));
  return out;
}

joint_frame b_then_a(const joint_frame& a, const joint_frame& b) {
  return {b.translation + b.rotation * a.translation, b.rotation * a.rotation};
}
joint_frame translations_added(const joint_frame& a, const joint_frame& b) {
  return {a.translation + b.translation, a.rotation * b.rotation};
}
joint_frame rotations_swapped(const joint_frame& a, const joint_frame& b) {
  return {a.translation + a.rotation * b.translation, b.rotation * a.rotation};
}
joint_frame rotated_by_b(const joint_frame& a, const joint_frame& b) {
  return {a.translation + b.rotation * b.translation, a.rotation * b.rotation};
}

}  // namespace

std::vector<Mistake> local_to_global_mistakes() {
  constexpr auto field = &LabFunctions::local_to_global;
  return {
      {"product_order",
       "G_j = L_j G_p(j) instead of G_j = G_p(j) L_j: the local frame applies first, then the parent's",
       swap_in<field, &chain<product_order>>},
      {"translation_not_rotated",
       "t_j = t_p + t_l: the local translation is in the parent's frame, so it turns with it: t_j = t_p + q_p t_l",
       swap_in<field, &chain<translation_not_rotated>>},
      {"parent_local_frame",
       "the parent's local frame L_p(j) used where its global frame G_p(j) is meant: keep the global frames computed "
       "so "
       "far and read the parent's there",
       swap_in<field, &chain<parent_local>>},
      {"translation_rotated_by_joint",
       "t_j = t_p + q_j t_l with the joint's own global rotation: the local translation turns with the parent only, "
       "t_j = t_p + q_p t_l",
       swap_in<field, &chain<rotated_by_joint>>},
  };
}

std::vector<Mistake> extract_bones_mistakes() {
  constexpr auto field = &LabFunctions::extract_bones;
  return {
      {"previous_joint_as_parent", "joint j - 1 taken for j's parent: true on a chain only; read parent_id[j]",
       swap_in<field, &bones_previous_joint>},
      {"root_bone_included", "a bone for the root: the root has no parent (parent_id = -1), so no bone",
       swap_in<field, &bones_root_included>},
      {"bone_ends_swapped", "each pair written (joint, parent): the sheet's bones go from the parent to the joint",
       swap_in<field, &bones_ends_swapped>},
  };
}

std::vector<Mistake> inversed_mistakes() {
  constexpr auto field = &LabFunctions::inversed;
  return {
      {"minus_t", "translation -t: the inverse translation is -(q^-1 t), t turned back by the inverse rotation first",
       swap_in<field, &each_joint<minus_t>>},
      {"rotation_not_inverted", "the rotation kept as q: the inverse frame turns the other way, q^-1 = conjugate(q)",
       swap_in<field, &each_joint<rotation_kept>>},
      {"translation_rotated_by_q", "-(q t): the translation is turned back by q^-1, not by q: -(q^-1 t)",
       swap_in<field, &each_joint<rotated_by_q>>},
      {"translation_not_negated", "q^-1 t without the minus: the inverse translation is -(q^-1 t)",
       swap_in<field, &each_joint<not_negated>>},
  };
}

std::vector<Mistake> multiply_mistakes() {
  constexpr auto field = &LabFunctions::multiply;
  return {
      {"wrong_order", "b_j a_j instead of a_j b_j: multiply(a, b) applies b first, then a",
       swap_in<field, &each_pair<b_then_a>>},
      {"translation_not_rotated", "t = t_a + t_b: b's translation turns with a, t = t_a + q_a t_b",
       swap_in<field, &each_pair<translations_added>>},
      {"rotations_swapped", "q = q_b q_a: quaternion products do not commute, q = q_a q_b",
       swap_in<field, &each_pair<rotations_swapped>>},
      {"translation_rotated_by_b", "t = t_a + q_b t_b: b's translation is turned by a's rotation, t = t_a + q_a t_b",
       swap_in<field, &each_pair<rotated_by_b>>},
  };
}

}  // namespace skinlab::grader
