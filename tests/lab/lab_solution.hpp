#pragma once
// The teaching solution (lab/solution) for the lab's C++ tests: built once per
// process as the grader builds it (build/lab/solution-HASH, shared with `grade
// --lab lab/solution` and every other test, under the build folder's lock) and
// loaded here. The student edition has no lab/solution: there a test that ctest
// runs with SKINLAB_SKIP_RETURN_CODE says so and exits with that code (reported as
// skipped); anywhere else its absence fails the test.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lab/grader/grader.hpp"
#include "lab/host/lab_build.hpp"
#include "lab/host/lab_library.hpp"

namespace lab_test {

inline std::string solution_dir() { return std::string(SKINLAB_SOURCE_DIR) + "/lab/solution"; }

inline void require_solution() {
  if (std::filesystem::exists(solution_dir() + "/skeleton.cpp")) return;
  constexpr const char* kWhy =
      "lab/solution is not in this tree (the student edition, scripts/student-edition.sh): this test grades the "
      "teaching solution";
  if (const char* skip = std::getenv("SKINLAB_SKIP_RETURN_CODE"); skip && *skip) {
    std::printf("skipped: %s\n", kWhy);
    std::fflush(stdout);
    std::exit(std::atoi(skip));
  }
  FAIL(kWhy);
}

inline const skinlab::lab_host::BuiltLab& built_solution() {
  require_solution();
  static const skinlab::lab_host::BuiltLab built =
      skinlab::lab_host::build_lab(solution_dir(), skinlab::lab_host::default_lab_build_settings());
  return built;
}

// The solution's table, loaded into this process once.
inline const skinlab::lab_host::LabFunctions& solution_functions() {
  static const skinlab::lab_host::LabLibrary library(built_solution());
  return library.functions();
}

// `table` graded (each question in a child of this process), on `questions` (all when empty).
inline skinlab::grader::GradeReport grade_table(
    const skinlab::lab_host::LabFunctions& table, std::vector<std::string> questions = {},
    double cpu_seconds = skinlab::lab_host::lab_child_limits().cpu_seconds) {
  skinlab::grader::GradeOptions options;
  options.questions = std::move(questions);
  options.limits.cpu_seconds = cpu_seconds;
  return skinlab::grader::grade([&table](skinlab::lab_host::ChildChannel&) { return table; }, options);
}

inline const skinlab::grader::QuestionResult& result_of(const skinlab::grader::GradeReport& report,
                                                        const std::string& id) {
  for (const skinlab::grader::QuestionResult& r : report.questions)
    if (r.id == id) return r;
  FAIL("no result for " << id);
  return report.questions.front();
}

}  // namespace lab_test
