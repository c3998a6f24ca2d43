// Skinning (part 3.3 of the sheet) and the weights' colours: Q19 binded_skeleton
// and apply_skinning, Q25 weight_colour.
#include "gpu/palette.hpp"
#include "lab/grader/case_data.hpp"
#include "lab/grader/mistakes.hpp"
#include "lab/grader/skinning_cases.hpp"
#include "lab/reference/lab_reference.hpp"

namespace skinlab::grader {

namespace {

using ::lab::mesh_skinned;
using ::lab::skeleton_geometry;

Case binded_case(std::string name, skeleton_geometry animated, skeleton_geometry bind) {
  std::string input = "animated_global " + describe(animated) + ", bind_global " + describe(bind);
  return skeleton_case(std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
    return call("binded_skeleton", t.binded_skeleton, animated, bind);
  });
}

Case skinning_case(std::string name, std::string input, mesh_skinned rest, skeleton_geometry binded) {
  input += ", binded " + describe(binded);
  std::vector<std::string> vertices;
  for (std::size_t v = 0; v < rest.positions.size(); ++v)
    vertices.push_back("rest " + format(rest.positions[v]) + ", weights " + describe(rest.weights[v]));
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            Output out;
            add_points(out, "vertex", call("apply_skinning", t.apply_skinning, rest, binded), kPositionTolerance,
                       vertices);
            return out;
          }};
}

std::vector<Case> skinning_cases(const GradeContext& context) {
  CaseRandom random(19);
  const skeleton_geometry identity(3);
  std::vector<Case> cases;
  cases.push_back(binded_case("binded_skeleton with the identity for bind pose", random.skeleton(3, 5), identity));
  const SheetBend bend = sheet_bend(2);
  cases.push_back(
      binded_case("binded_skeleton of the sheet's 60 degrees (figure 4)", bend.animated_global, bend.bind_global));
  cases.push_back(binded_case("binded_skeleton of random frames", random.skeleton(4, 5), random.skeleton(4, 5)));

  mesh_skinned one;
  one.positions = {{1, 2, 3}};
  one.weights.resize(1);
  one.weights[0].influences[3] = {2, 1.0f};
  cases.push_back(skinning_case("apply_skinning: one vertex, its one influence in slot 3", "rest mesh: 1 vertex", one,
                                random.skeleton(3, 5)));
  mesh_skinned cylinder = reference_cylinder(4, 50, 40, 40);
  cylinder.weights = lab_reference::rigid_weights(cylinder, 50);
  cases.push_back(skinning_case("apply_skinning: the sheet's figure 4 (rigid weights, joint 1 at 60 degrees)",
                                "the sheet's cylinder, rigid weights", cylinder, bend.binded));
  const RandomSkin skin = random_skin(random, 20, 6);
  cases.push_back(
      skinning_case("apply_skinning: random weights over six joints", "20 random vertices", skin.mesh, skin.binded));
  if (context.student_mesh_ok && context.student && context.student->build_cylinder) {
    mesh_skinned own = context.student->build_cylinder(4, 50, 12, 10);
    own.weights = lab_reference::linear_weights(own, 50);
    cases.push_back(skinning_case("apply_skinning on your own cylinder (Q3), linear weights, joint 1 at 60 degrees",
                                  "build_cylinder(4, 50, 12, 10)", own, bend.binded));
  }
  return cases;
}

Case colour_case(std::string name, std::vector<::lab::vertex_weight_parameter> weights) {
  std::vector<glm::vec3> palette;
  for (int j = 0; j < 6; ++j) palette.push_back(gpu::joint_colour(j));
  std::string input = "joint_colours (the project's palette):";
  for (const glm::vec3& c : palette) (input += " ") += format(c);
  return {std::move(name), std::move(input), [=](const LabFunctions& t, const Calls& call) {
            Output out;
            for (std::size_t v = 0; v < weights.size(); ++v)
              out.add("colour of vertex " + std::to_string(v),
                      call("weight_colour", t.weight_colour, weights[v], palette), kUnitTolerance,
                      describe(weights[v]).insert(0, "weights "));
            return out;
          }};
}

std::vector<Case> colour_cases(const GradeContext&) {
  ::lab::vertex_weight_parameter one, two;
  one.influences[0] = {2, 1.0f};
  two.influences[0] = {1, 0.3f};
  two.influences[1] = {4, 0.7f};
  CaseRandom random(25);
  return {colour_case("one influence", {one}), colour_case("two influences, the larger second", {two}),
          colour_case("random weights over six joints", random_skin(random, 10, 6).mesh.weights)};
}

}  // namespace

std::vector<Question> skinning_questions() {
  return {
      {"Q19", "binded_skeleton S = T B^-1 and apply_skinning p = sum w S p0: figure 4, six random influences, one",
       "binded_skeleton and apply_skinning", "skinning.cpp",
       "S_j = T_j B_j^-1 is multiply(T, inversed(B)); p = sum over the influences of w_i (q_j p0 + t_j), S = binded",
       "inversed (Q17) and multiply (Q18)", skinning_cases, skinning_mistakes()},
      {"Q25", "weight_colour: the joints' colours blended by the weights", "weight_colour", "skinning.cpp",
       "colour = sum over the influences of w_i joint_colours[j_i]", nullptr, colour_cases, weight_colour_mistakes()},
  };
}

}  // namespace skinlab::grader
