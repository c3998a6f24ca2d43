// Every known mistake is caught and named: the solution's table with that one
// function swapped for the mistake's variant fails exactly the mistake's
// question, with that name; every other question still passes.
#include <catch2/catch.hpp>

#include <set>

#include "tests/lab/lab_solution.hpp"

using namespace skinlab;

namespace {

void check_mistakes_of(const std::string& id) {
  const grader::Question* question = grader::find_question(id);
  REQUIRE(question);
  REQUIRE_FALSE(question->mistakes.empty());
  for (const grader::Mistake& m : question->mistakes) {
    DYNAMIC_SECTION(id << " " << m.name) {
      lab_host::LabFunctions table = lab_test::solution_functions();
      m.apply(table);
      const grader::GradeReport report = lab_test::grade_table(table);
      for (const grader::QuestionResult& r : report.questions) {
        INFO(r.id << ": " << grader::status_name(r.status) << " " << r.case_name << " | " << r.at << " | expected "
                  << r.expected << " | got " << r.got << " | mistake " << r.mistake);
        if (r.id == id) {
          CHECK(r.status == grader::QuestionStatus::fail);
          CHECK(r.mistake == m.name);
          CHECK_FALSE(r.hint.empty());
        } else {
          CHECK(r.status == grader::QuestionStatus::pass);
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("mistakes: at least 25, names unique within each question", "[lab][mistakes]") {
  const std::vector<grader::NamedMistake> all = grader::all_mistakes();
  CHECK(all.size() >= 25);
  for (const grader::Question& q : grader::questions()) {
    std::set<std::string> names;
    for (const grader::Mistake& m : q.mistakes) CHECK(names.insert(m.name).second);
  }
}

// One test case per question, a section per mistake.
#define SKINLAB_MISTAKES_OF(ID) \
  TEST_CASE("mistakes of " ID " are named", "[lab][mistakes][solution]") { check_mistakes_of(ID); }
SKINLAB_MISTAKES_OF("Q3")
SKINLAB_MISTAKES_OF("Q8")
SKINLAB_MISTAKES_OF("Q10")
SKINLAB_MISTAKES_OF("Q11")
SKINLAB_MISTAKES_OF("Q13")
SKINLAB_MISTAKES_OF("Q15")
SKINLAB_MISTAKES_OF("Q16")
SKINLAB_MISTAKES_OF("Q17")
SKINLAB_MISTAKES_OF("Q18")
SKINLAB_MISTAKES_OF("Q19")
SKINLAB_MISTAKES_OF("Q20")
SKINLAB_MISTAKES_OF("Q21")
SKINLAB_MISTAKES_OF("Q22")
SKINLAB_MISTAKES_OF("Q23")
SKINLAB_MISTAKES_OF("Q25")
SKINLAB_MISTAKES_OF("Q28")

TEST_CASE("mistakes: every question with a mistake has its test case above", "[lab][mistakes]") {
  const std::set<std::string> tested = {"Q3",  "Q8",  "Q10", "Q11", "Q13", "Q15", "Q16", "Q17",
                                        "Q18", "Q19", "Q20", "Q21", "Q22", "Q23", "Q25", "Q28"};
  for (const grader::Question& q : grader::questions())
    if (!q.mistakes.empty()) CHECK(tested.count(q.id) == 1);
}
