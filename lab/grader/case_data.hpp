#pragma once
// What the questions' cases are made of: inputs drawn from a seeded generator
// (the same on every run), inputs written as numbers for the report, outputs
// written as items, and the tolerances, each derived from float rounding.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lab/grader/output.hpp"
#include "lab/grader/question.hpp"
#include "lab/lab.hpp"

namespace skinlab::grader {

// Tolerances. Float's unit roundoff is 6e-8; a rigid product costs a few
// roundings of each component.
// Quaternion components after up to 5 products of unit quaternions: ~1e-6; 10x.
inline constexpr double kRotationTolerance = 1e-5;
// Translations up to 30 after up to 5 products: ~3e-5 (ulp(30) = 2e-6 a rounding); 3x.
inline constexpr double kTranslationTolerance = 1e-4;
// Skinned positions up to 60 from up to six weighted terms: ~5e-5; 4x.
inline constexpr double kPositionTolerance = 2e-4;
// Weights and colours in [0, 1], a division and a subtraction: ~2e-7; 5x.
inline constexpr double kUnitTolerance = 1e-6;

class CaseRandom {
 public:
  explicit CaseRandom(std::uint32_t seed) : engine_(seed) {}
  // Uniform in [lo, hi), from mt19937's raw output (the same everywhere).
  float uniform(float lo, float hi);
  int integer(int lo, int hi);     // [lo, hi]
  glm::vec3 vector(float extent);  // each coordinate in [-extent, extent)
  glm::quat rotation();            // a unit quaternion, w of either sign
  ::lab::joint_frame frame(float extent);
  ::lab::skeleton_geometry skeleton(int joints, float extent);

 private:
  std::mt19937 engine_;
};

// Inputs as numbers: "t (1, 2, 3) q (1, 0, 0, 0)", "[-1, 0, 1]", ...
std::string describe(const ::lab::joint_frame& f);
std::string describe(const ::lab::skeleton_geometry& s);
std::string describe(const ::lab::skeleton_parent_id& parents);
std::string describe(const ::lab::vertex_weight_parameter& w);
std::string describe_number(double v);

// The rotation of `degrees` about `axis`.
glm::quat turn(const glm::vec3& axis, float degrees);

// "number of joints", then each joint's translation and rotation.
// `prefix` starts each label ("key 2 ").
void add_skeleton(Output& out, const ::lab::skeleton_geometry& s, const std::string& prefix = {},
                  double translation_tolerance = kTranslationTolerance, double rotation_tolerance = kRotationTolerance);
// A case whose answer is a skeleton, compared as add_skeleton lists it.
Case skeleton_case(std::string name, std::string input,
                   std::function<::lab::skeleton_geometry(const LabFunctions&, const Calls&)> answer);

// "number of vertices", then each vertex's weight on joints 0 to 5 (whatever the
// slots) and what lies on joints outside them; `positions` say where each vertex is.
void add_weights(Output& out, const std::vector<::lab::vertex_weight_parameter>& w,
                 const std::vector<glm::vec3>& positions);
// "number of LABELs", then each point: "LABEL i".
void add_points(Output& out, const char* label, const std::vector<glm::vec3>& points, double tolerance,
                const std::vector<std::string>& inputs = {});

// A mesh of the reference's cylinder (lab_reference::build_cylinder), with weights.
::lab::mesh_skinned reference_cylinder(float radius, float length, int around, int along);

}  // namespace skinlab::grader
