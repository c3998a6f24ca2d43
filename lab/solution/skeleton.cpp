// The skeleton's operations (the sheet's skeleton_geometry file): Q10, Q11, Q17, Q18.
#include "lab.hpp"

namespace lab {

skeleton_geometry local_to_global(const skeleton_geometry& local, const skeleton_parent_id& parent_id) {
  skeleton_geometry global(local.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const int p = parent_id[j];
    if (p < 0) {
      global[j] = local[j];
      continue;
    }
    // G_j = G_p L_j (Q9): q_j = q_p q_l, t_j = t_p + q_p t_l. The parent comes
    // first, so its global frame is already known.
    const joint_frame& parent = global[static_cast<std::size_t>(p)];
    global[j].rotation = parent.rotation * local[j].rotation;
    global[j].translation = parent.translation + parent.rotation * local[j].translation;
  }
  return global;
}

std::vector<glm::vec3> extract_bones(const skeleton_geometry& global, const skeleton_parent_id& parent_id) {
  std::vector<glm::vec3> bones;
  for (std::size_t j = 0; j < global.size(); ++j) {
    const int p = parent_id[j];
    if (p < 0) continue;
    bones.push_back(global[static_cast<std::size_t>(p)].translation);
    bones.push_back(global[j].translation);
  }
  return bones;
}

skeleton_geometry inversed(const skeleton_geometry& skeleton) {
  skeleton_geometry inverse(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    // x = q y + t  gives  y = q^-1 x - q^-1 t.
    const glm::quat q_inverse = glm::conjugate(skeleton[j].rotation);  // unit: the inverse
    inverse[j].rotation = q_inverse;
    inverse[j].translation = -(q_inverse * skeleton[j].translation);
  }
  return inverse;
}

skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b) {
  skeleton_geometry product(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    product[j].rotation = a[j].rotation * b[j].rotation;
    product[j].translation = a[j].translation + a[j].rotation * b[j].translation;
  }
  return product;
}

}  // namespace lab
