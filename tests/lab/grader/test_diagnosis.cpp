// The diagnosis names a mistake only when the answer is that mistake: a wrong
// answer no known mistake gives is named by none, and a mistake that a family of
// answers makes is named for each of them. On the reference's table, with the
// one function swapped, graded in this process.
#include <catch2/catch.hpp>

#include "lab/grader/grader.hpp"
#include "lab/reference/lab_reference.hpp"

using namespace skinlab;

namespace {

grader::QuestionResult grade_one(const std::string& id, const lab_host::LabFunctions& table) {
  const grader::Question* q = grader::find_question(id);
  REQUIRE(q);
  grader::GradeContext context;
  context.student = &table;
  return grader::grade_question(*q, context, nullptr);
}

lab::skeleton_geometry local_kept(const lab::skeleton_geometry& local, const lab::skeleton_parent_id&) { return local; }
std::vector<lab::vertex_weight_parameter> half_and_half(const lab::mesh_skinned& mesh, float) {
  std::vector<lab::vertex_weight_parameter> w(mesh.positions.size());
  for (lab::vertex_weight_parameter& v : w) v.influences = {{{0, 0.5f}, {1, 0.5f}}};
  return w;
}
std::vector<lab::vertex_weight_parameter> both_ramps_up(const lab::mesh_skinned& mesh, float length) {
  std::vector<lab::vertex_weight_parameter> w(mesh.positions.size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    const float s = glm::clamp(mesh.positions[v].z / length, 0.0f, 1.0f);
    w[v].influences = {{{0, s}, {1, s}}};
  }
  return w;
}
lab::skeleton_animation bend_about_z(float length) {
  lab::skeleton_animation keys = lab_reference::cylinder_animation(length);
  for (std::size_t k = 0; k < keys.size(); ++k)
    keys[k][1].rotation = glm::angleAxis(glm::radians(30.0f * static_cast<float>(k)), glm::vec3(0, 0, 1));
  return keys;
}
int key_plus_one(int elapsed, int duration, int count) { return (elapsed / duration + 1) % count; }

}  // namespace

TEST_CASE("diagnosis: the reference passes its own checks", "[lab][diagnosis]") {
  for (const grader::Question& q : grader::questions()) {
    if (q.grade) continue;  // Q28 needs a shader; the solution's is graded end to end
    INFO(q.id);
    CHECK(grade_one(q.id, lab_host::reference_functions()).status == grader::QuestionStatus::pass);
  }
}

TEST_CASE("diagnosis: a wrong answer no known mistake gives is named by none", "[lab][diagnosis]") {
  lab_host::LabFunctions t = lab_host::reference_functions();
  t.local_to_global = local_kept;
  t.linear_weights = half_and_half;
  t.current_key = key_plus_one;
  for (const char* id : {"Q10", "Q20", "Q15"}) {
    const grader::QuestionResult r = grade_one(id, t);
    INFO(id << ": " << r.at << " expected " << r.expected << " got " << r.got);
    CHECK(r.status == grader::QuestionStatus::fail);
    CHECK(r.mistake.empty());
    CHECK_FALSE(r.hint.empty());  // the sheet's formula
  }
}

TEST_CASE("diagnosis: a family of answers with the same mistake", "[lab][diagnosis]") {
  lab_host::LabFunctions t = lab_host::reference_functions();
  t.cylinder_animation = bend_about_z;  // the wrong axis's variant turns about y
  t.linear_weights = both_ramps_up;     // the variant's sums are others
  CHECK(grade_one("Q13", t).mistake == "wrong_axis");
  CHECK(grade_one("Q20", t).mistake == "not_summing_to_one");
}

TEST_CASE("diagnosis: a function missing from the table is not started", "[lab][diagnosis]") {
  lab_host::LabFunctions t = lab_host::reference_functions();
  t.slerp = nullptr;
  const grader::QuestionResult partial = grade_one("Q21", t);
  CHECK(partial.status == grader::QuestionStatus::fail);  // lerp is done
  CHECK(partial.got == "slerp is not started");
  t.lerp = nullptr;
  CHECK(grade_one("Q21", t).status == grader::QuestionStatus::not_started);
}
