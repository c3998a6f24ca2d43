// The shader interface declared once in C++ (gpu/shader_interface.hpp) is what
// the linked programs see: attribute locations and types (the influences split
// four and two), uniform names (each active at the C++ name, through the macro the
// GLSL declares it by), each skinning method's arrays and attributes, and
// mesh.vert's joint colours equal to gpu::joint_colour (palette.cpp), read back by
// transform feedback of its weight colour.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "core/model/mesh.hpp"
#include "core/model/skin_weights.hpp"
#include "core/skin/skinning_method.hpp"
#include "gpu/gl_handle.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/mesh_uniforms.hpp"
#include "gpu/palette.hpp"
#include "gpu/shader_interface.hpp"
#include "gpu/shader_program.hpp"
#include "gpu_fixture.hpp"

using namespace skinlab;

namespace {

struct NamedAttribute {
  const char* name;
  GLuint location;
};

void check_attributes(const gpu::ShaderProgram& program, std::initializer_list<NamedAttribute> attributes) {
  for (const NamedAttribute& a : attributes) {
    INFO(program.label() << ": " << a.name);
    CHECK(glGetAttribLocation(program.id(), a.name) == static_cast<GLint>(a.location));
  }
}

// Each uniform the GLSL declares by its macro is active at the C++ name.
void check_uniforms(const gpu::ShaderProgram& program, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    INFO(program.label() << ": " << name);
    CHECK(program.uniform(name) >= 0);
  }
}

// The GL type of an active attribute, or 0.
GLenum attribute_type(const gpu::ShaderProgram& program, const char* name) {
  GLint count = 0;
  glGetProgramiv(program.id(), GL_ACTIVE_ATTRIBUTES, &count);
  for (GLint i = 0; i < count; ++i) {
    char found[64];
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(program.id(), static_cast<GLuint>(i), sizeof found, nullptr, &size, &type, found);
    if (std::string(found) == name) return type;
  }
  return 0;
}

void check_mesh_program(const gpu::ShaderProgram& program) {
  check_attributes(program, {{"a_position", gpu::attribute::position},
                             {"a_normal", gpu::attribute::normal},
                             {"a_uv", gpu::attribute::uv},
                             {"a_joints_a", gpu::attribute::joints_a},
                             {"a_joints_b", gpu::attribute::joints_b},
                             {"a_weights_a", gpu::attribute::weights_a},
                             {"a_weights_b", gpu::attribute::weights_b}});
  // Six influences: four in the first attribute, two in the second (MAX_INFLUENCES).
  CHECK(attribute_type(program, "a_joints_a") == GL_INT_VEC4);
  CHECK(attribute_type(program, "a_joints_b") == GL_INT_VEC2);
  CHECK(attribute_type(program, "a_weights_a") == GL_FLOAT_VEC4);
  CHECK(attribute_type(program, "a_weights_b") == GL_FLOAT_VEC2);
  const gpu::MeshUniformLocations u = gpu::locate_mesh_uniforms(program);
  for (int i = 0; i < gpu::kMeshUniformCount; ++i) {
    INFO(program.label() << ": " << gpu::kMeshUniformNames[i]);
    CHECK(u[static_cast<std::size_t>(i)] >= 0);
  }
}

// The skinning arrays each method's program declares (its shaders/skin_*.glsl),
// and whether it reads the vertex's centre, as the methods are written.
struct MethodInterface {
  SkinningMethod method;
  std::vector<const char*> arrays;
  bool centre;
};

}  // namespace

TEST_CASE("the mesh programs' attribute locations and uniforms are shader_interface's", "[gpu][shader_interface]") {
  (void)test::headless();  // a current context
  const gpu::ShaderProgram static_program = gpu::mesh_program();
  check_mesh_program(static_program);
  CHECK(glGetAttribLocation(static_program.id(), "a_centre") == -1);
  const MethodInterface methods[] = {
      {SkinningMethod::linear_blend, {"u_skinning"}, false},
      {SkinningMethod::dual_quaternion, {"u_dual_quaternions"}, false},
      {SkinningMethod::centres_of_rotation, {"u_skinning", "u_rotations"}, true},
  };
  REQUIRE(std::size(methods) == kSkinningMethodCount);
  for (const MethodInterface& m : methods) {
    const gpu::ShaderProgram program = gpu::mesh_program(m.method, 3);
    check_mesh_program(program);
    for (const char* array : gpu::skinning_uniform::kAll) {
      const bool declared = std::find(m.arrays.begin(), m.arrays.end(), std::string(array)) != m.arrays.end();
      INFO(program.label() << ": " << array << "[0]");
      CHECK((program.uniform((std::string(array) + "[0]").c_str()) >= 0) == declared);
    }
    INFO(program.label() << ": a_centre");
    CHECK(glGetAttribLocation(program.id(), "a_centre") ==
          (m.centre ? static_cast<GLint>(gpu::attribute::centre) : -1));
  }
}

TEST_CASE("the overlay programs' attribute locations and uniforms are shader_interface's", "[gpu][shader_interface]") {
  (void)test::headless();
  gpu::ProgramDesc d;
  d.stages = {{GL_VERTEX_SHADER, &gpu::shader_source("overlay.vert")},
              {GL_FRAGMENT_SHADER, &gpu::shader_source("overlay_point.frag")}};
  const gpu::ShaderProgram points(d);
  check_attributes(points,
                   {{"a_position", gpu::overlay_attribute::position}, {"a_colour", gpu::overlay_attribute::colour}});
  check_uniforms(points, {gpu::overlay_uniform::view_projection, gpu::overlay_uniform::point_size});
  gpu::ProgramDesc l;
  l.stages = {{GL_VERTEX_SHADER, &gpu::shader_source("overlay.vert")},
              {GL_GEOMETRY_SHADER, &gpu::shader_source("overlay_line.geom")},
              {GL_FRAGMENT_SHADER, &gpu::shader_source("overlay_line.frag")}};
  const gpu::ShaderProgram lines(l);
  check_uniforms(lines, {gpu::overlay_uniform::view_projection, gpu::overlay_uniform::viewport_size,
                         gpu::overlay_uniform::line_width});
}

TEST_CASE("the ground program's uniforms are shader_interface's", "[gpu][shader_interface]") {
  (void)test::headless();
  gpu::ProgramDesc d;
  d.stages = {{GL_VERTEX_SHADER, &gpu::shader_source("ground.vert")},
              {GL_FRAGMENT_SHADER, &gpu::shader_source("ground.frag")}};
  const gpu::ShaderProgram ground(d);
  for (const char* name : gpu::ground_uniform::kAll) {
    INFO(name);
    CHECK(ground.uniform(name) >= 0);
  }
}

TEST_CASE("the defines carry the C++ constants", "[gpu][shader_interface]") {
  const std::string& defines = gpu::shader_interface_defines();
  CHECK(defines.find("#define A_JOINTS_A " + std::to_string(gpu::attribute::joints_a) + "\n") != std::string::npos);
  CHECK(defines.find("#define COLOURING_WEIGHTS " + std::to_string(gpu::colouring_mode::weights) + "\n") !=
        std::string::npos);
  CHECK(defines.find("#define COLOURING_FLAT " + std::to_string(gpu::colouring_mode::flat) + "\n") !=
        std::string::npos);
  CHECK(defines.find("#define A_CENTRE 7\n") != std::string::npos);
  CHECK(defines.find("#define A_OVERLAY_COLOUR " + std::to_string(gpu::overlay_attribute::colour) + "\n") !=
        std::string::npos);
  // The influences: six, the last two in one ivec2 and one vec2.
  CHECK(kMaxInfluences == 6);
  CHECK(defines.find("#define MAX_INFLUENCES 6\n") != std::string::npos);
  CHECK(defines.find("#define JOINTS_B_TYPE ivec2\n") != std::string::npos);
  CHECK(defines.find("#define WEIGHTS_B_TYPE vec2\n") != std::string::npos);
  // Uniforms: the macro the GLSL uses, defined to the name the C++ looks up, once each.
  CHECK(gpu::uniform_macro(gpu::skinning_uniform::skinning) == "U_SKINNING");
  CHECK(std::string(gpu::skinning_uniform::skinning) == "u_skinning");
  CHECK(std::string(gpu::kMeshUniformNames[gpu::u_texture_tint]) == "u_texture_tint");
  const auto defined_once = [&](const char* name) {
    const std::string line = "#define " + gpu::uniform_macro(name) + " " + name + "\n";
    const std::size_t at = defines.find(line);
    return at != std::string::npos && defines.find(line, at + 1) == std::string::npos;
  };
  for (const char* name : gpu::kMeshUniformNames) CHECK(defined_once(name));
  for (const char* name : gpu::skinning_uniform::kAll) CHECK(defined_once(name));
  for (const char* name : gpu::ground_uniform::kAll) CHECK(defined_once(name));
  for (const char* name : gpu::overlay_uniform::kAll) CHECK(defined_once(name));
}

TEST_CASE("mesh.vert's joint colours are gpu::joint_colour", "[gpu][shader_interface]") {
  (void)test::headless();
  // One vertex per joint 0..39 wholly on that joint, then blends of two.
  constexpr int kJoints = 40;
  const int blends = 8;
  const std::size_t n = kJoints + blends;
  Mesh mesh;
  mesh.positions.assign(n, glm::vec3(0.0f));
  mesh.normals.assign(n, glm::vec3(0.0f, 1.0f, 0.0f));
  SkinWeights weights;
  weights.resize(n);
  for (int j = 0; j < kJoints; ++j) weights.set(static_cast<std::size_t>(j), 0, j, 1.0f);
  for (int b = 0; b < blends; ++b) {
    const auto v = static_cast<std::size_t>(kJoints + b);
    weights.set(v, 0, 3 * b + 1, 0.25f);
    weights.set(v, 5, 5 * b + 2, 0.75f);  // the last slot, a_joints_b.y
  }
  const gpu::MeshBuffers buffers(mesh, weights);

  // mesh.vert alone (static), capturing its weight colour; nothing rasterized.
  gpu::ProgramDesc d;
  d.stages = {{GL_VERTEX_SHADER, &gpu::shader_source("mesh.vert")}};
  d.feedback_varyings = {"v_weight_colour"};
  const gpu::ShaderProgram program(d);
  const gpu::Buffer captured = gpu::generate<gpu::Buffer>(glGenBuffers);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured.get());
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(n * sizeof(glm::vec3)), nullptr, GL_STREAM_READ);
  program.use();
  buffers.bind_rest();
  glEnable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.get());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<glm::vec3> colours(n);
  glBindBuffer(GL_COPY_READ_BUFFER, captured.get());  // glBindBufferBase(..., 0) unbound the generic target
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(glm::vec3)), colours.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  gpu::check_gl("joint colour read-back");

  for (int j = 0; j < kJoints; ++j) {
    INFO("joint " << j);
    const glm::vec3 expected = gpu::joint_colour(j), got = colours[static_cast<std::size_t>(j)];
    for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(expected[c]).margin(1e-5));
  }
  for (int b = 0; b < blends; ++b) {
    INFO("blend " << b);
    const glm::vec3 expected = 0.25f * gpu::joint_colour(3 * b + 1) + 0.75f * gpu::joint_colour(5 * b + 2);
    const glm::vec3 got = colours[static_cast<std::size_t>(kJoints + b)];
    for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(expected[c]).margin(1e-5));
  }
}
