#pragma once
// Grading a table of the lab's functions: each question in a child process of
// its own, under a time limit (lab_host::run_in_child), so a crash or an endless
// loop fails that question alone and the others still run.
#include <functional>
#include <string>
#include <vector>

#include "lab/grader/grade_report.hpp"
#include "lab/grader/question.hpp"

namespace skinlab::grader {

// How a question's child gets the student's table: it loads the library there
// (its static initializers run in the child too). Announce what may crash on `channel`.
using TableSource = std::function<LabFunctions(lab_host::ChildChannel& channel)>;

struct GradeOptions {
  std::vector<std::string> questions;  // ids ("Q10"), in any order; empty: every question
  lab_host::ChildLimits limits = lab_host::lab_child_limits();
};

// Grades the questions in the sheet's order; `on_result` hears each as it ends.
// Q3 is graded first when chosen: once it passes, later questions also run the
// reference on the student's own cylinder.
GradeReport grade(const TableSource& student, const GradeOptions& options,
                  const std::function<void(const QuestionResult&)>& on_result = {});

// One question in this process, by its cases (what a child does; for tests of the
// checks themselves). `channel` hears the cases and the student's calls.
QuestionResult grade_question(const Question& question, const GradeContext& context, lab_host::ChildChannel* channel);

// `cases` of `question` in order until the first that fails (what grade_question
// does for a question graded by its cases; Q28's own grading after its prechecks).
QuestionResult grade_cases(const Question& question, const std::vector<Case>& cases, const GradeContext& context,
                           lab_host::ChildChannel* channel);

// The known mistake among `question`'s that gives `got` on `c`, or nullptr.
const Mistake* diagnose(const Question& question, const Case& c, const Output& expected, const Output& got);

// Every known mistake, with its question (for tests and docs/lab.md's list).
struct NamedMistake {
  const Question* question;
  const Mistake* mistake;
};
std::vector<NamedMistake> all_mistakes();

}  // namespace skinlab::grader
