// The lab's vertex shader: its inputs, generated from the shader interface, are
// the ones the stub and the solution list; a compile error names the file's line.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "gpu/context.hpp"
#include "gpu/shader_interface.hpp"
#include "lab/host/lab_shader.hpp"
#include "tests/lab/lab_solution.hpp"

using namespace skinlab;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The comment block a lab shader lists its inputs in, without the "// ".
std::string listed_inputs(const std::string& text) {
  const std::string start = "MAX_JOINTS is the joint count):\n", end = "// ---\n";
  const auto from = text.find(start);
  if (from == std::string::npos) return {};
  const auto to = text.find(end, from);
  std::istringstream lines(text.substr(from + start.size(), to - from - start.size()));
  std::string line, out;
  while (std::getline(lines, line)) out += (line.rfind("// ", 0) == 0 ? line.substr(3) : line) + "\n";
  return out;
}

}  // namespace

TEST_CASE("shader: the inputs come from the shader interface", "[lab][shader]") {
  const std::string& inputs = lab_host::lab_shader_inputs();
  CHECK_THAT(inputs, Catch::Contains("layout(location = " + std::to_string(gpu::attribute::joints_b) +
                                     ") in ivec2 a_joints_b;"));
  CHECK_THAT(inputs, Catch::Contains("uniform mat4 " + std::string(gpu::skinning_uniform::skinning) + "[MAX_JOINTS];"));
  CHECK_THAT(inputs, Catch::Contains("out vec3 " + std::string(gpu::kFeedbackVaryings[0]) + ";"));
}

TEST_CASE("shader: the stub and the solution list exactly the generated inputs", "[lab][shader]") {
  CHECK(listed_inputs(read(SKINLAB_SOURCE_DIR "/lab/student/skinning.vert")) == lab_host::lab_shader_inputs());
}

TEST_CASE("shader: docs/lab.md lists them as they are", "[lab][shader]") {
  CHECK_THAT(read(SKINLAB_SOURCE_DIR "/docs/lab.md"),
             Catch::Contains("```glsl\n" + lab_host::lab_shader_inputs() + "```"));
}

TEST_CASE("shader: the solution lists them too", "[lab][shader][solution]") {
  lab_test::require_solution();
  CHECK(listed_inputs(read(SKINLAB_SOURCE_DIR "/lab/solution/skinning.vert")) == lab_host::lab_shader_inputs());
}

TEST_CASE("shader: the stub's marker, not a comment naming it", "[lab][shader]") {
  CHECK(lab_host::shader_not_started(read(SKINLAB_SOURCE_DIR "/lab/student/skinning.vert")));
  CHECK(lab_host::shader_not_started("void f();\n  #  define LAB_NOT_STARTED\n"));
  CHECK_FALSE(lab_host::shader_not_started("// #define LAB_NOT_STARTED\nvoid main() {}\n"));
  CHECK_FALSE(lab_host::shader_not_started("#define LAB_NOT_STARTED_YET\n"));
}

TEST_CASE("shader: a compile error is the file's line, a good shader links", "[lab][shader]") {
  const std::unique_ptr<gpu::GlContext> context = gpu::create_headless_context();
  const std::string good = read(SKINLAB_SOURCE_DIR "/lab/student/skinning.vert");
  CHECK(lab_host::build_lab_shader(good, "student/skinning.vert", 6).valid());
  const std::string bad = "void main() {\n  tf_position = a_position;\n  tf_normal = no_such_thing;\n}\n";
  CHECK_THROWS_WITH(
      lab_host::build_lab_shader(bad, "mine/skinning.vert", 6),
      Catch::StartsWith("mine/skinning.vert:3:") && Catch::Contains("error:") && Catch::Contains("no_such_thing"));
}
