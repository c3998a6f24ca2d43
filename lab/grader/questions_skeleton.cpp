// The skeleton's questions (the sheet's skeleton_geometry file): Q10 local_to_global,
// Q11 extract_bones, Q17 inversed, Q18 multiply.
#include "lab/grader/case_data.hpp"
#include "lab/grader/mistakes.hpp"

namespace skinlab::grader {

namespace {

using ::lab::skeleton_geometry;
using ::lab::skeleton_parent_id;

const glm::vec3 kX(1, 0, 0), kZ(0, 0, 1);

Case local_to_global_case(std::string name, skeleton_parent_id parents, skeleton_geometry local) {
  std::string input = "parent_id " + describe(parents) + ", local " + describe(local);
  return skeleton_case(std::move(name), std::move(input), [parents, local](const LabFunctions& t, const Calls& call) {
    return call("local_to_global", t.local_to_global, local, parents);
  });
}

std::vector<Case> local_to_global_cases(const GradeContext&) {
  CaseRandom random(10);
  std::vector<Case> cases;
  cases.push_back(local_to_global_case("one joint (a root)", {-1}, random.skeleton(1, 5)));
  // By hand: t_1 = (1, 2, 0) + Rz(90) (0, 1, 0) = (0, 2, 0); q_1 = Rz(90) Rx(90).
  cases.push_back(local_to_global_case("two joints: a turned root, its child turned again", {-1, 0},
                                       {{{1, 2, 0}, turn(kZ, 90)}, {{0, 1, 0}, turn(kX, 90)}}));
  cases.push_back(local_to_global_case("chain of 3 joints", {-1, 0, 1}, random.skeleton(3, 5)));
  cases.push_back(local_to_global_case("chain of 5 joints", {-1, 0, 1, 2, 3}, random.skeleton(5, 5)));
  cases.push_back(local_to_global_case("branching tree of 6 joints", {-1, 0, 0, 1, 1, 3}, random.skeleton(6, 5)));
  // The sheet's check (Q10): joints at z = 0, 25, 50.
  cases.push_back(
      local_to_global_case("the cylinder's bind pose (length 50)", {-1, 0, 1},
                           {{{0, 0, 0}, {1, 0, 0, 0}}, {{0, 0, 25}, {1, 0, 0, 0}}, {{0, 0, 25}, {1, 0, 0, 0}}}));
  return cases;
}

Case extract_bones_case(std::string name, skeleton_parent_id parents, skeleton_geometry global) {
  std::string input = "parent_id " + describe(parents) + ", global " + describe(global);
  std::vector<std::string> ends;  // what each point of the answer is
  for (std::size_t j = 0; j < parents.size(); ++j)
    if (parents[j] >= 0) {
      const std::string bone = "bone " + std::to_string(parents[j]) + "-" + std::to_string(j);
      ends.push_back(bone + ": joint " + std::to_string(parents[j]));
      ends.push_back(bone + ": joint " + std::to_string(j));
    }
  return {std::move(name), std::move(input), [parents, global, ends](const LabFunctions& t, const Calls& call) {
            Output out;
            add_points(out, "point", call("extract_bones", t.extract_bones, global, parents), kTranslationTolerance,
                       ends);
            return out;
          }};
}

std::vector<Case> extract_bones_cases(const GradeContext&) {
  CaseRandom random(11);
  std::vector<Case> cases;
  cases.push_back(
      extract_bones_case("the cylinder's bind pose (global, length 50)", {-1, 0, 1},
                         {{{0, 0, 0}, {1, 0, 0, 0}}, {{0, 0, 25}, {1, 0, 0, 0}}, {{0, 0, 50}, {1, 0, 0, 0}}}));
  cases.push_back(extract_bones_case("branching tree of 5 joints", {-1, 0, 0, 1, 2}, random.skeleton(5, 5)));
  return cases;
}

Case inversed_case(std::string name, skeleton_geometry s) {
  std::string input = "skeleton " + describe(s);
  return skeleton_case(std::move(name), std::move(input),
                       [s](const LabFunctions& t, const Calls& call) { return call("inversed", t.inversed, s); });
}

std::vector<Case> inversed_cases(const GradeContext&) {
  CaseRandom random(17);
  std::vector<Case> cases;
  cases.push_back(
      inversed_case("identity, then a translation", {{{0, 0, 0}, {1, 0, 0, 0}}, {{1, 2, 3}, {1, 0, 0, 0}}}));
  // By hand: q^-1 = Rz(-90), -(q^-1 t) = -Rz(-90) (1, 0, 1) = (0, 1, -1).
  cases.push_back(inversed_case("a quarter turn about z and a translation", {{{1, 0, 1}, turn(kZ, 90)}}));
  cases.push_back(inversed_case("5 random frames", random.skeleton(5, 5)));
  return cases;
}

Case multiply_case(std::string name, skeleton_geometry a, skeleton_geometry b) {
  std::string input = "a " + describe(a) + ", b " + describe(b);
  return skeleton_case(std::move(name), std::move(input),
                       [a, b](const LabFunctions& t, const Calls& call) { return call("multiply", t.multiply, a, b); });
}

std::vector<Case> multiply_cases(const GradeContext&) {
  CaseRandom random(18);
  std::vector<Case> cases;
  cases.push_back(multiply_case("identity times a frame", {{{0, 0, 0}, {1, 0, 0, 0}}}, {{{1, 2, 3}, turn(kX, 30)}}));
  // By hand: q = Rz(90) Rx(90), t = (1, 0, 0) + Rz(90) (0, 1, 0) = (0, 0, 0).
  cases.push_back(multiply_case("two turned frames", {{{1, 0, 0}, turn(kZ, 90)}}, {{{0, 1, 0}, turn(kX, 90)}}));
  const skeleton_geometry a = random.skeleton(4, 5), b = random.skeleton(4, 5);
  cases.push_back(multiply_case("4 random frames, a b", a, b));
  cases.push_back(multiply_case("the same frames, b a", b, a));
  return cases;
}

}  // namespace

std::vector<Question> skeleton_questions() {
  return {
      {"Q10", "local_to_global: G_j = G_p(j) L_j on chains of 1-5 joints, a tree, the cylinder", "local_to_global",
       "skeleton.cpp",
       "G_j = G_p(j) L_j (Q9): q_j = q_p q_l and t_j = t_p + q_p t_l, with the parent's global frame, computed first",
       nullptr, local_to_global_cases, local_to_global_mistakes()},
      {"Q11", "extract_bones: a (parent, joint) pair of global positions per non-root joint", "extract_bones",
       "skeleton.cpp",
       "for each joint j with a parent p (parent_id[j] >= 0), in joint order: the positions of p, then of j", nullptr,
       extract_bones_cases, extract_bones_mistakes()},
      {"Q17", "inversed: q^-1 and -(q^-1 t) for each joint", "inversed", "skeleton.cpp",
       "the inverse of x -> q x + t is x -> q^-1 x - q^-1 t: rotation conjugate(q), translation -(conjugate(q) * t)",
       nullptr, inversed_cases, inversed_mistakes()},
      {"Q18", "multiply: a_j b_j for each joint, random frames in both orders", "multiply", "skeleton.cpp",
       "a_j b_j applies b_j first: q = q_a q_b, t = t_a + q_a t_b", nullptr, multiply_cases, multiply_mistakes()},
  };
}

}  // namespace skinlab::grader
