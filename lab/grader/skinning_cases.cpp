#include "lab/grader/skinning_cases.hpp"

#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

SheetBend sheet_bend(int key) {
  namespace ref = lab_reference;
  const ::lab::skeleton_parent_id parents = ref::cylinder_parent_id();
  SheetBend b;
  b.animated_global = ref::local_to_global(ref::cylinder_animation(50)[static_cast<std::size_t>(key)], parents);
  b.bind_global = ref::local_to_global(ref::cylinder_bind_pose(50), parents);
  b.binded = ref::binded_skeleton(b.animated_global, b.bind_global);
  return b;
}

RandomSkin random_skin(CaseRandom& random, int vertices, int joints) {
  RandomSkin s;
  for (int v = 0; v < vertices; ++v) {
    s.mesh.positions.push_back(random.vector(10));
    ::lab::vertex_weight_parameter w;
    float sum = 0;
    for (::lab::joint_weight& i : w.influences) {
      i = {random.integer(0, joints - 1), random.uniform(0.05f, 1.0f)};
      sum += i.weight;
    }
    for (::lab::joint_weight& i : w.influences) i.weight /= sum;
    s.mesh.weights.push_back(w);
  }
  s.binded = random.skeleton(joints, 5);
  return s;
}

}  // namespace skinlab::grader
