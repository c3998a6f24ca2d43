// The shader loader's #include (gpu/shader_sources.hpp): a chunk's text in place
// of the line, each chunk once, #line directives that keep the driver's line
// numbers the files' own, errors that name the file and line; and the embedded
// chunks of shaders/ (a skinning method's file pulls in rotation_blend.glsl).
#include <catch2/catch.hpp>

#include <string>

#include "core/error.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/shader_sources.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

namespace {

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string error_of(const gpu::ShaderSource& source, std::span<const gpu::ShaderSource> library) {
  try {
    (void)gpu::expand_includes(source, library);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("#include puts each chunk in place once, with #line for the files' own numbers", "[gpu][shaders]") {
  const gpu::ShaderSource library[] = {
      {"a.glsl", "float a() { return 1.0; }\n"},
      {"b.glsl", "#include \"a.glsl\"\nfloat b() { return a(); }\n"},
  };
  const gpu::ShaderSource main{"main.vert",
                               "// top\n#include \"b.glsl\"\n  #include \"a.glsl\"  // again\nvoid main() {}\n"};
  const gpu::ExpandedSource e = gpu::expand_includes(main, library);
  // b is source string 1 and pulls in a as 2; main's second #include of a is an empty line.
  CHECK(e.text ==
        "// top\n"
        "#line 1 1\n"
        "#line 1 2\n"
        "float a() { return 1.0; }\n"
        "#line 2 1\n"
        "float b() { return a(); }\n"
        "#line 3 0\n"
        "\n"
        "void main() {}\n");
  REQUIRE(e.included.size() == 2);
  CHECK(e.included[0] == "b.glsl");
  CHECK(e.included[1] == "a.glsl");

  // Without an #include the text is the file's, as it is.
  const gpu::ShaderSource plain{"plain.vert", "void main() {}"};
  CHECK(gpu::expand_includes(plain, library).text == "void main() {}");
  CHECK(gpu::expand_includes(plain, library).included.empty());

  // A chunk that includes the file being expanded, or itself, gets nothing more.
  const gpu::ShaderSource loop[] = {{"c.glsl", "#include \"c.glsl\"\n#include \"loop.vert\"\nint c;\n"},
                                    {"loop.vert", "#include \"c.glsl\"\n"}};
  const gpu::ShaderSource& root = loop[1];
  CHECK(gpu::expand_includes(root, loop).text == "#line 1 1\n\n\nint c;\n#line 2 0\n");
}

TEST_CASE("#include of no such file or in another form names the file and line", "[gpu][shaders]") {
  const gpu::ShaderSource library[] = {{"a.glsl", "float a;\n"}};
  CHECK(error_of({"m.vert", "int x;\n#include \"missing.glsl\"\n"}, library) ==
        "shaders/m.vert:2: #include \"missing.glsl\": no such file in shaders/");
  CHECK(error_of({"m.vert", "#include <a.glsl>\n"}, library) ==
        "shaders/m.vert:1: #include expects a file of shaders/ in double quotes, #include \"name.glsl\"");
  CHECK(error_of({"m.vert", "#include \"a.glsl\" junk\n"}, library) ==
        "shaders/m.vert:1: #include \"a.glsl\" is followed by 'junk'");
  // A chunk's error names the chunk.
  const gpu::ShaderSource nested[] = {{"bad.glsl", "\n\n#include \"gone.glsl\"\n"}};
  CHECK(error_of({"m.vert", "#include \"bad.glsl\"\n"}, nested) ==
        "shaders/bad.glsl:3: #include \"gone.glsl\": no such file in shaders/");
}

TEST_CASE("the embedded skinning methods include the rotation blend once", "[gpu][shaders]") {
  const std::string rotate = "vec3 rotate(vec4 q, vec3 v)";
  REQUIRE(occurrences(std::string(gpu::shader_source("rotation_blend.glsl").text), rotate) == 1);
  for (const char* method : {"skin_dqs.glsl", "skin_cor.glsl"}) {
    INFO(method);
    const gpu::ExpandedSource e = gpu::expand_includes(gpu::shader_source(method));
    CHECK(occurrences(e.text, rotate) == 1);
    REQUIRE(e.included.size() == 1);
    CHECK(e.included[0] == "rotation_blend.glsl");
  }
}

TEST_CASE("after an #include the driver's line numbers are the file's", "[gpu][shaders][errors]") {
  (void)test::headless();
  // The error is on line 4 of the file, after a chunk of many lines.
  const gpu::ShaderSource broken{"broken_after_include.vert",
                                 "#include \"rotation_blend.glsl\"\n"
                                 "void main() {\n"
                                 "  gl_Position = vec4(rotate(vec4(0.0, 0.0, 0.0, 1.0), vec3(1.0)), 1.0);\n"
                                 "  gl_Position += undeclared_thing;\n"
                                 "}\n"};
  gpu::ProgramDesc desc;
  desc.stages = {{GL_VERTEX_SHADER, &broken}};
  CHECK_THROWS_WITH(gpu::ShaderProgram(desc), Catch::Contains("shaders/broken_after_include.vert") &&
                                                  Catch::Contains("0:4(") && Catch::Contains("undeclared_thing") &&
                                                  Catch::Contains("[source string 1: shaders/rotation_blend.glsl]"));
  gpu::check_gl("after a failed compile");
}
