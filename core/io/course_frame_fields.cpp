#include "core/io/course_frame_fields.hpp"

#include <cmath>
#include <string>

namespace skinlab {

XyzQuaternion read_xyz_quaternion(const LineReader& reader, Fields& fields, const char* form) {
  XyzQuaternion out;
  out.xyz.x = fields.real("x");
  out.xyz.y = fields.real("y");
  out.xyz.z = fields.real("z");
  const float x = fields.real("qx"), y = fields.real("qy"), z = fields.real("qz"), w = fields.real("qw");
  fields.expect_end(form);
  const double norm = std::sqrt(double(x) * x + double(y) * y + double(z) * z + double(w) * w);
  if (!(norm > 1e-6))
    throw reader.error("the quaternion (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                       ", " + std::to_string(w) + ") has zero length");
  const auto s = static_cast<float>(1.0 / norm);
  out.rotation = glm::quat(w * s, x * s, y * s, z * s);
  return out;
}

}  // namespace skinlab
