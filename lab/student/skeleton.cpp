// The skeleton's operations (the sheet's skeleton_geometry file). Each function's
// contract is in lab.hpp and docs/lab.md; replace each `throw not_started(...)`
// by your code, then run `make grade`.
#include "lab.hpp"

namespace lab {

// Q10.
skeleton_geometry local_to_global(const skeleton_geometry& local, const skeleton_parent_id& parent_id) {
  (void)local, (void)parent_id;
  throw not_started("local_to_global");
}

// Q11.
std::vector<glm::vec3> extract_bones(const skeleton_geometry& global, const skeleton_parent_id& parent_id) {
  (void)global, (void)parent_id;
  throw not_started("extract_bones");
}

// Q17.
skeleton_geometry inversed(const skeleton_geometry& skeleton) {
  (void)skeleton;
  throw not_started("inversed");
}

// Q18.
skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b) {
  (void)a, (void)b;
  throw not_started("multiply");
}

}  // namespace lab
