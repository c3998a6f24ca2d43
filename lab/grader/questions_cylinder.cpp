// The cylinder's questions (part 3 of the sheet): Q3 build_cylinder, Q8 its
// bind pose and parents, Q13 its animation, Q16 and Q20 its weights.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "lab/grader/case_data.hpp"
#include "lab/grader/cylinder_summary.hpp"
#include "lab/grader/mistakes.hpp"

namespace skinlab::grader {

namespace {

using ::lab::mesh_skinned;

// Q3: any tessellation of the right tube passes, so the check compares what the
// mesh is (cylinder_summary), not how it is stored.
Case build_cylinder_case(std::string name, float radius, float length, int around, int along) {
  std::string input = "build_cylinder(" + describe_number(radius) + ", " + describe_number(length) + ", " +
                      std::to_string(around) + ", " + std::to_string(along) + ")";
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            return cylinder_summary(call("build_cylinder", t.build_cylinder, radius, length, around, along), radius,
                                    length, around, along);
          }};
}

std::vector<Case> build_cylinder_cases(const GradeContext&) {
  return {
      build_cylinder_case("the smallest tube: 3 around, 2 rings", 1.0f, 2.0f, 3, 2),
      build_cylinder_case("8 around, 5 rings", 4.0f, 50.0f, 8, 5),
      build_cylinder_case("odd counts: 7 around, 9 rings", 2.5f, 10.0f, 7, 9),
      build_cylinder_case("the sheet's cylinder (Q4)", 4.0f, 50.0f, 40, 40),
  };
}

// Q8 -----------------------------------------------------------------------------

std::vector<Case> bind_pose_cases(const GradeContext&) {
  std::vector<Case> cases;
  cases.push_back({"the parents", "cylinder_parent_id()", [](const LabFunctions& t, const Calls& call) {
                     const ::lab::skeleton_parent_id parents = call("cylinder_parent_id", t.cylinder_parent_id);
                     Output out;
                     out.add_count("number of joints", parents.size());
                     for (std::size_t j = 0; j < parents.size(); ++j)
                       out.add_number("parent of joint " + std::to_string(j), static_cast<double>(parents[j]), 0.0);
                     return out;
                   }});
  for (const float length : {50.0f, 10.0f})
    cases.push_back(skeleton_case("the bind pose, length " + describe_number(length),
                                  "cylinder_bind_pose(" + describe_number(length) + ")",
                                  [length](const LabFunctions& t, const Calls& call) {
                                    return call("cylinder_bind_pose", t.cylinder_bind_pose, length);
                                  }));
  return cases;
}

// Q13 ----------------------------------------------------------------------------

std::vector<Case> animation_cases(const GradeContext&) {
  std::vector<Case> cases;
  for (const float length : {50.0f, 20.0f})
    cases.push_back({"the bend, length " + describe_number(length),
                     "cylinder_animation(" + describe_number(length) + ")",
                     [length](const LabFunctions& t, const Calls& call) {
                       const ::lab::skeleton_animation keys = call("cylinder_animation", t.cylinder_animation, length);
                       Output out;
                       out.add_count("number of keys", keys.size());
                       for (std::size_t k = 0; k < keys.size(); ++k)
                         add_skeleton(out, keys[k], "key " + std::to_string(k) + " ");
                       return out;
                     }});
  return cases;
}

// Q16, Q20 -----------------------------------------------------------------------

// The meshes the weights are asked for: the reference's cylinders (no vertex at
// exactly length / 2, where either joint would do), and the student's own once
// their Q3 passed.
struct WeightMesh {
  std::string name, input;
  mesh_skinned mesh;
  float length;
};

std::vector<WeightMesh> weight_meshes(const GradeContext& context) {
  std::vector<WeightMesh> meshes = {
      {"a short cylinder", "5 around, 6 rings, length 8", reference_cylinder(1, 8, 5, 6), 8},
      {"12 around, 10 rings", "radius 4, length 50", reference_cylinder(4, 50, 12, 10), 50},
      {"the sheet's cylinder", "radius 4, length 50, 40 around, 40 rings", reference_cylinder(4, 50, 40, 40), 50},
  };
  if (context.student_mesh_ok && context.student && context.student->build_cylinder)
    meshes.push_back({"your own cylinder (Q3)", "build_cylinder(4, 50, 12, 10)",
                      context.student->build_cylinder(4, 50, 12, 10), 50});
  return meshes;
}

std::vector<Case> weight_cases(const GradeContext& context, bool linear) {
  std::vector<Case> cases;
  for (WeightMesh& m : weight_meshes(context)) {
    const mesh_skinned mesh = std::move(m.mesh);
    const float length = m.length;
    const char* name = linear ? "linear_weights" : "rigid_weights";
    cases.push_back({m.name, std::string(name) + " of " + m.input, [=](const LabFunctions& t, const Calls& call) {
                       Output out;
                       add_weights(out,
                                   linear ? call(name, t.linear_weights, mesh, length)
                                          : call(name, t.rigid_weights, mesh, length),
                                   mesh.positions);
                       return out;
                     }});
  }
  return cases;
}

std::vector<Case> rigid_weight_cases(const GradeContext& context) { return weight_cases(context, false); }
std::vector<Case> linear_weight_cases(const GradeContext& context) { return weight_cases(context, true); }

}  // namespace

std::vector<Question> cylinder_questions() {
  return {
      {"Q3", "build_cylinder: radius, length along z, rings, samples, outward triangles (any tessellation)",
       "build_cylinder", "cylinder.cpp",
       "ring i at z = length i / (samples_along - 1), vertex k at angle 2 pi k / samples_around, radius from the z "
       "axis; two triangles per quad, counter-clockwise seen from outside",
       nullptr, build_cylinder_cases, build_cylinder_mistakes()},
      {"Q8", "cylinder_parent_id and cylinder_bind_pose: parents -1, 0, 1; joints L/2 apart along z, no rotation",
       "cylinder_bind_pose and cylinder_parent_id", "cylinder.cpp",
       "local frames (Q7): joint 1 is (0, 0, L/2) from joint 0, joint 2 (0, 0, L/2) from joint 1; the identity is "
       "glm::quat(1, 0, 0, 0)",
       nullptr, bind_pose_cases, bind_pose_mistakes()},
      {"Q13", "cylinder_animation: 4 keys, joint 1 turned 0, 30, 60, 90 degrees about its local x",
       "cylinder_animation", "cylinder.cpp",
       "key k: the bind pose with joint 1's rotation glm::angleAxis(glm::radians(30.0f * k), glm::vec3(1, 0, 0))",
       "cylinder_bind_pose (Q8)", animation_cases, cylinder_animation_mistakes()},
      {"Q16", "rigid_weights: joint 0 below length / 2, joint 1 above, weight 1", "rigid_weights", "cylinder.cpp",
       "a vertex with z < length / 2 gets (joint 0, weight 1), the others (joint 1, weight 1); the other slots weight "
       "0",
       nullptr, rigid_weight_cases, rigid_weights_mistakes()},
      {"Q20", "linear_weights: joint 1's weight z / length, joint 0's the rest", "linear_weights", "cylinder.cpp",
       "w1 = z / length (clamped to [0, 1]) on joint 1 and w0 = 1 - w1 on joint 0: they sum to 1", nullptr,
       linear_weight_cases, linear_weights_mistakes()},
  };
}

}  // namespace skinlab::grader
