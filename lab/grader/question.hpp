#pragma once
// One question of the lab sheet as the grader checks it: the cases it runs (from
// the smallest), the function of the lab's table each case calls, and the known
// mistakes it recognises. A case runs on any table: the reference's gives the
// expected output, the student's what they got, a mistake's (the reference with
// one function swapped for a wrong variant) what that mistake would give.
#include <functional>
#include <string>
#include <vector>

#include "lab/grader/output.hpp"
#include "lab/host/child_process.hpp"
#include "lab/host/lab_functions.hpp"

namespace skinlab::grader {

using lab_host::LabFunctions;

// How a case calls the table's functions: a student's call is announced to the
// grader's parent process first (a crash there names the function); a missing
// function is not started.
class Calls {
 public:
  explicit Calls(lab_host::ChildChannel* channel = nullptr) : channel_(channel) {}

  template <class R, class... P, class... A>
  R operator()(const char* name, R (*f)(P...), A&&... args) const {
    if (!f) throw ::lab::not_started(name);
    return run(name, [&] { return f(std::forward<A>(args)...); });
  }
  // `code` (the student's, returning a value), announced as `name`.
  template <class F>
  auto run(const char* name, F&& code) const {
    if (!channel_) return code();
    channel_->entering(name);
    auto r = code();
    channel_->left();
    return r;
  }

 private:
  lab_host::ChildChannel* channel_;
};

struct Case {
  std::string name;   // "chain of 3 joints"
  std::string input;  // its inputs, as numbers
  std::function<Output(const LabFunctions&, const Calls&)> run;
};

// What the cases may use beyond their own inputs.
struct GradeContext {
  // The student's build_cylinder passed Q3: later questions add a case on the
  // student's own cylinder (the reference applied to it too).
  bool student_mesh_ok = false;
  const LabFunctions* student = nullptr;
};

struct Mistake {
  const char* name;  // "product_order"
  const char* hint;  // what the student did, and the sheet's formula that says otherwise
  // The reference's table with this mistake made: the wrong variant in place of
  // the question's function (lab/grader/mistakes_*.cpp).
  void (*apply)(LabFunctions& table);
  // Instead of comparing with the variant's output: whether `got` shows this
  // mistake, for one a family of answers makes (weights not summing to 1).
  bool (*shows)(const Output& expected, const Output& got) = nullptr;
};

struct QuestionResult;

struct Question {
  const char* id;         // "Q10"
  const char* checks;     // one line: what is checked
  const char* functions;  // "local_to_global"
  const char* file;       // the student's file: "skeleton.cpp"
  const char* formula;    // the hint for a wrong answer no known mistake explains
  // The lab functions the student's code may call on the way, answered by the
  // reference (lab/host/inner_calls.hpp), or nullptr: "interpolated (Q22), local_to_global (Q10)".
  const char* uses;
  std::vector<Case> (*cases)(const GradeContext& context);
  std::vector<Mistake> mistakes;
  // A question graded otherwise than by cases on tables (Q28 on the GPU); null for the others.
  QuestionResult (*grade)(const Question& question, const GradeContext& context,
                          lab_host::ChildChannel* channel) = nullptr;
};

// Every graded question in the sheet's order.
const std::vector<Question>& questions();
const Question* find_question(const std::string& id);

// The questions of each part (questions_*.cpp), gathered by questions().
std::vector<Question> cylinder_questions();       // Q3, Q8, Q13, Q16, Q20
std::vector<Question> skeleton_questions();       // Q10, Q11, Q17, Q18
std::vector<Question> interpolation_questions();  // Q15, Q21, Q22, Q23
std::vector<Question> skinning_questions();       // Q19, Q25
std::vector<Question> shader_questions();         // Q28

}  // namespace skinlab::grader
