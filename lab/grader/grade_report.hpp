#pragma once
// What grading says, question by question: the status, and for a wrong answer
// the smallest failing case (its inputs, the item that differs, the expected and
// the obtained value), the known mistake it matches, and a hint. The CLI prints
// it as a table or as JSON (app/cli/cmd_grade.cpp); a viewer shows it in a panel.
#include <string>
#include <string_view>
#include <vector>

namespace skinlab::grader {

enum class QuestionStatus { pass, fail, not_started, crashed, timeout };
// "pass", "fail", "not_started", "crashed", "timeout" (the JSON's words).
const char* status_name(QuestionStatus status);

struct QuestionResult {
  std::string id;      // "Q10"
  std::string checks;  // what was checked, one line
  QuestionStatus status = QuestionStatus::fail;
  // The case that failed (fail, crashed, timeout); all empty otherwise.
  std::string case_name;   // "chain of 3 joints"
  std::string case_input;  // its inputs
  std::string at;          // the item that differs: "joint 2 translation", with its own inputs
  std::string expected, got;
  std::string mistake;  // the known mistake the answer matches, "" when none
  std::string hint;

  bool has_case() const { return !case_name.empty(); }
};

struct GradeReport {
  std::vector<QuestionResult> questions;
  int passed() const;
  int total() const { return static_cast<int>(questions.size()); }
  bool all_passed() const { return passed() == total(); }
};

// A result through a pipe (a question's child process to the grader).
std::string serialize(const QuestionResult& r);
QuestionResult deserialize(std::string_view bytes);

}  // namespace skinlab::grader
