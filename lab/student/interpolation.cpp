// Time and interpolation (part 3.4 of the sheet). Each function's contract is in
// lab.hpp and docs/lab.md; replace each `throw not_started(...)` by your code,
// then run `make grade`.
#include <cmath>

#include "lab.hpp"

namespace lab {

// Q15.
int current_key(int elapsed_ms, int key_duration_ms, int key_count) {
  (void)elapsed_ms, (void)key_duration_ms, (void)key_count;
  throw not_started("current_key");
}

// Q21.
glm::vec3 lerp(const glm::vec3& p1, const glm::vec3& p2, float alpha) {
  (void)p1, (void)p2, (void)alpha;
  throw not_started("lerp");
}

// Q21.
glm::quat slerp(const glm::quat& q1, const glm::quat& q2, float alpha) {
  (void)q1, (void)q2, (void)alpha;
  throw not_started("slerp");
}

// Q22.
skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {
  (void)a, (void)b, (void)alpha;
  throw not_started("interpolated");
}

// Q23.
skeleton_geometry pose_at(const skeleton_animation& animation, const skeleton_parent_id& parent_id, int key,
                          float alpha) {
  (void)animation, (void)parent_id, (void)key, (void)alpha;
  throw not_started("pose_at");
}

}  // namespace lab
