// Q28 before its cases: a folder without skinning.vert or with the stub's marker is
// not started; a shader that does not compile fails with the driver's first error
// at the file's own line. In this process, on the reference's table.
#include <catch2/catch.hpp>

#include "lab/grader/grader.hpp"

using namespace skinlab;

namespace {

grader::QuestionResult grade_shader(const std::string& text, const std::string& path) {
  lab_host::LabFunctions table = lab_host::reference_functions();
  table.skinning_vert = text;
  table.skinning_vert_path = path;
  grader::GradeContext context;
  context.student = &table;
  return grader::grade_question(*grader::find_question("Q28"), context, nullptr);
}

}  // namespace

TEST_CASE("shader question: no skinning.vert, or the stub's marker, is not started", "[lab][shader]") {
  const grader::QuestionResult none = grade_shader("", "");
  CHECK(none.status == grader::QuestionStatus::not_started);
  CHECK_THAT(none.hint, Catch::Contains("no skinning.vert"));
  const grader::QuestionResult stub = grade_shader("#define LAB_NOT_STARTED\nvoid main() {}\n", "lab/skinning.vert");
  CHECK(stub.status == grader::QuestionStatus::not_started);
}

TEST_CASE("shader question: a compile error fails Q28 at the file's line", "[lab][shader]") {
  const grader::QuestionResult r = grade_shader("void main() {\n  tf_position = a_position\n}\n", "mine/skinning.vert");
  CHECK(r.status == grader::QuestionStatus::fail);
  CHECK(r.case_name == "building skinning.vert");
  CHECK_THAT(r.got, Catch::StartsWith("mine/skinning.vert:3:") && Catch::Contains("error:"));
}

TEST_CASE("shader question: a shader that skins nothing fails at the first vertex that moves", "[lab][shader]") {
  const std::string rest =
      "void main() {\n  tf_position = a_position;\n  tf_normal = a_normal;\n"
      "  gl_Position = vec4(a_position, 1.0);\n}\n";
  const grader::QuestionResult r = grade_shader(rest, "mine/skinning.vert");
  CHECK(r.status == grader::QuestionStatus::fail);
  CHECK_THAT(r.at, Catch::Contains("tf_position"));
  CHECK(r.mistake.empty());
}
