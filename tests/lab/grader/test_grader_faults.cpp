// A student function that crashes, never returns or throws fails its question
// only, named; the other questions still run and pass.
#include <catch2/catch.hpp>

#include <csignal>
#include <stdexcept>

#include "tests/lab/lab_solution.hpp"

using namespace skinlab;

namespace {

// A segmentation fault as the kernel delivers it (a null read would be undefined
// behaviour, which the sanitized build stops at before any signal).
float segmentation_fault() {
  std::raise(SIGSEGV);
  return 0.0f;
}

std::vector<glm::vec3> crashing_apply_skinning(const lab::mesh_skinned& rest, const lab::skeleton_geometry&) {
  return {glm::vec3(segmentation_fault()), rest.positions.front()};
}

volatile bool forever = true;
lab::skeleton_geometry endless_inversed(const lab::skeleton_geometry& s) {
  while (forever) {
  }
  return s;
}

glm::vec3 throwing_lerp(const glm::vec3&, const glm::vec3&, float) { throw std::invalid_argument("alpha"); }

}  // namespace

TEST_CASE("grader faults: a crash, an endless loop, an exception, each its own question's", "[lab][faults][solution]") {
  lab_host::LabFunctions table = lab_test::solution_functions();
  table.apply_skinning = crashing_apply_skinning;
  table.inversed = endless_inversed;
  table.lerp = throwing_lerp;
  const grader::GradeReport report = lab_test::grade_table(table, {}, 2.0);
  for (const grader::QuestionResult& r : report.questions) {
    INFO(r.id << ": " << grader::status_name(r.status) << " " << r.got);
    if (r.id == "Q19") {
      CHECK(r.status == grader::QuestionStatus::crashed);
      CHECK(r.got == "crashed (signal 11) in apply_skinning");
      CHECK(r.case_name == "apply_skinning: one vertex, its one influence in slot 3");
    } else if (r.id == "Q17") {
      CHECK(r.status == grader::QuestionStatus::timeout);
      CHECK(r.got == "timed out after 2 s in inversed");
    } else if (r.id == "Q21") {
      CHECK(r.status == grader::QuestionStatus::crashed);
      CHECK(r.got == "threw std::invalid_argument (alpha) in lerp");
    } else {
      CHECK(r.status == grader::QuestionStatus::pass);
    }
  }
  CHECK(report.passed() == report.total() - 3);
}

TEST_CASE("grader faults: a library that crashes while loading fails every question, named", "[lab][faults]") {
  const grader::GradeReport report = grader::grade(
      [](lab_host::ChildChannel& channel) -> lab_host::LabFunctions {
        channel.entering("loading liblab.so");
        segmentation_fault();
        return {};
      },
      grader::GradeOptions{{"Q10", "Q28"}, lab_host::lab_child_limits()});
  REQUIRE(report.questions.size() == 2);
  for (const grader::QuestionResult& r : report.questions) {
    CHECK(r.status == grader::QuestionStatus::crashed);
    CHECK(r.got == "crashed (signal 11) in loading liblab.so");
  }
}
