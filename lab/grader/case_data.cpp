#include "lab/grader/case_data.hpp"

#include <cmath>
#include <cstdio>

#include "core/math/rigid_frame.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

float CaseRandom::uniform(float lo, float hi) {
  const double u = static_cast<double>(engine_()) / 4294967296.0;  // [0, 1)
  return lo + static_cast<float>(u) * (hi - lo);
}

int CaseRandom::integer(int lo, int hi) {
  return lo + static_cast<int>(engine_() % static_cast<std::uint32_t>(hi - lo + 1));
}

glm::vec3 CaseRandom::vector(float extent) {
  const float x = uniform(-extent, extent), y = uniform(-extent, extent), z = uniform(-extent, extent);
  return {x, y, z};
}

glm::quat CaseRandom::rotation() {
  for (;;) {
    const float w = uniform(-1, 1), x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
    const glm::quat q(w, x, y, z);
    const float n = glm::length(q);
    if (n > 0.2f && n <= 1.0f) return q / n;
  }
}

::lab::joint_frame CaseRandom::frame(float extent) {
  const glm::vec3 t = vector(extent);
  const glm::quat q = rotation();
  return {t, q};
}

::lab::skeleton_geometry CaseRandom::skeleton(int joints, float extent) {
  ::lab::skeleton_geometry s;
  for (int j = 0; j < joints; ++j) s.push_back(frame(extent));
  return s;
}

std::string describe_number(double v) { return format_values({v}); }

std::string describe(const ::lab::joint_frame& f) { return "t " + format(f.translation) + " q " + format(f.rotation); }

std::string describe(const ::lab::skeleton_geometry& s) {
  std::string text;
  for (std::size_t j = 0; j < s.size(); ++j) text += (j ? "; " : "") + std::to_string(j) + ": " + describe(s[j]);
  return "[" + text + "]";
}

std::string describe(const ::lab::skeleton_parent_id& parents) {
  std::string text;
  for (std::size_t j = 0; j < parents.size(); ++j) text += (j ? ", " : "") + std::to_string(parents[j]);
  return "[" + text + "]";
}

std::string describe(const ::lab::vertex_weight_parameter& w) {
  std::string text;
  for (const ::lab::joint_weight& i : w.influences)
    if (i.weight != 0.0f)
      text += (text.empty() ? "" : ", ") + ("joint " + std::to_string(i.joint) + " " + describe_number(i.weight));
  return "{" + text + "}";
}

glm::quat turn(const glm::vec3& axis, float degrees) { return axis_angle(axis, degrees); }

void add_skeleton(Output& out, const ::lab::skeleton_geometry& s, const std::string& prefix,
                  double translation_tolerance, double rotation_tolerance) {
  out.add_count(prefix + "number of joints", s.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    out.add(prefix + "joint " + std::to_string(j) + " translation", s[j].translation, translation_tolerance);
    out.add_rotation(prefix + "joint " + std::to_string(j) + " rotation", s[j].rotation, rotation_tolerance);
  }
}

Case skeleton_case(std::string name, std::string input,
                   std::function<::lab::skeleton_geometry(const LabFunctions&, const Calls&)> answer) {
  return {std::move(name), std::move(input), [answer = std::move(answer)](const LabFunctions& t, const Calls& call) {
            Output out;
            add_skeleton(out, answer(t, call));
            return out;
          }};
}

void add_weights(Output& out, const std::vector<::lab::vertex_weight_parameter>& w,
                 const std::vector<glm::vec3>& positions) {
  out.add_count("number of vertices", w.size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    std::vector<double> by_joint(7, 0.0);  // joints 0-5, then any other
    for (const ::lab::joint_weight& i : w[v].influences)
      by_joint[i.joint >= 0 && i.joint < 6 ? static_cast<std::size_t>(i.joint) : 6] += i.weight;
    const std::string at = v < positions.size() ? "at " + format(positions[v]) : std::string();
    out.add("vertex " + std::to_string(v) + " weights on joints 0-5 and others", by_joint, kUnitTolerance, at);
  }
}

void add_points(Output& out, const char* label, const std::vector<glm::vec3>& points, double tolerance,
                const std::vector<std::string>& inputs) {
  out.add_count(std::string("number of ") + label + "s", points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out.add(std::string(label) + " " + std::to_string(i), points[i], tolerance, i < inputs.size() ? inputs[i] : "");
}

::lab::mesh_skinned reference_cylinder(float radius, float length, int around, int along) {
  return lab_reference::build_cylinder(radius, length, around, along);
}

}  // namespace skinlab::grader
