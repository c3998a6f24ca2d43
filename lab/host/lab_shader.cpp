#include "lab/host/lab_shader.hpp"

#include <regex>

#include <glm/gtc/type_ptr.hpp>

#include "core/model/cylinder.hpp"
#include "core/model/skin_weights.hpp"
#include "gpu/context.hpp"
#include "gpu/shader_interface.hpp"

namespace skinlab::lab_host {

namespace {

// An attribute's declaration: its location from the interface, its type and name as mesh.vert has them.
std::string attribute(GLuint location, const char* type, const char* name, const char* comment) {
  return "layout(location = " + std::to_string(location) + ") in " + type + " " + name + ";  // " + comment + "\n";
}

std::string make_inputs() {
  // Influences 0-3 in one attribute, the rest in the other (MeshBuffers' layout).
  constexpr int rest = gpu::kInfluencesB;
  const std::string ivec_rest = "ivec" + std::to_string(rest);  // kInfluencesB is 2 to 4
  const std::string vec_rest = "vec" + std::to_string(rest);
  const std::string last = std::to_string(kMaxInfluences - 1);
  std::string text;
  text += attribute(gpu::attribute::position, "vec3", "a_position", "p0, the rest position");
  text += attribute(gpu::attribute::normal, "vec3", "a_normal", "the rest normal");
  text += attribute(gpu::attribute::joints_a, "ivec4", "a_joints_a", "the joints of influences 0-3");
  text += attribute(gpu::attribute::joints_b, ivec_rest.c_str(), "a_joints_b", ("of influences 4-" + last).c_str());
  text += attribute(gpu::attribute::weights_a, "vec4", "a_weights_a", "the weights of influences 0-3");
  text += attribute(gpu::attribute::weights_b, vec_rest.c_str(), "a_weights_b", ("of influences 4-" + last).c_str());
  text += "uniform mat4 " + std::string(gpu::skinning_uniform::skinning) + "[MAX_JOINTS];  // S_j = T_j B_j^-1\n";
  text += "uniform mat4 " + std::string(gpu::kMeshUniformNames[gpu::u_placement]) + ";  // model to world\n";
  text += "uniform mat4 " + std::string(gpu::kMeshUniformNames[gpu::u_view_projection]) + ";  // world to clip\n";
  text += "out vec3 " + std::string(gpu::kFeedbackVaryings[0]) + ";  // write: the skinned position, model space\n";
  text += "out vec3 " + std::string(gpu::kFeedbackVaryings[1]) + ";  // write: the skinned unit normal\n";
  return text;
}

// "0:12(5): error: `foo' undeclared" in Mesa's log (its lines joined by
// ShaderProgram): the line, the column, the message up to the next entry.
std::string first_glsl_error(const std::string& log, const std::string& path) {
  static const std::regex entry(R"((\d+):(\d+)\((\d+)\): error: (.*?)(?= \d+:\d+\(\d+\): |$))");
  std::smatch m;
  if (std::regex_search(log, m, entry)) return path + ":" + m[2].str() + ":" + m[3].str() + ": error: " + m[4].str();
  return path + ": " + log;
}

}  // namespace

const std::string& lab_shader_inputs() {
  static const std::string text = make_inputs();
  return text;
}

bool shader_not_started(std::string_view text) {
  static const std::regex marker(R"((^|\n)[ \t]*#[ \t]*define[ \t]+LAB_NOT_STARTED\b)");
  return std::regex_search(std::string(text), marker);
}

gpu::ShaderProgram build_lab_shader(const std::string& text, const std::string& path, int max_joints) {
  const gpu::ShaderSource source{"skinning.vert", text};
  gpu::ProgramDesc desc;
  desc.stages = {{GL_VERTEX_SHADER, &source}};
  desc.defines = {"MAX_JOINTS " + std::to_string(max_joints)};
  desc.declarations = lab_shader_inputs();
  desc.feedback_varyings = {gpu::kFeedbackVaryings[0], gpu::kFeedbackVaryings[1]};
  try {
    return gpu::ShaderProgram(desc);
  } catch (const Error& e) {
    const std::string what = e.what();
    const std::string compile = "does not compile";
    if (const auto at = what.find(compile); at != std::string::npos) {
      const auto log = what.find(": ", at);
      throw LabShaderError(first_glsl_error(log == std::string::npos ? what : what.substr(log + 2), path));
    }
    const auto link = what.find("does not link: ");
    throw LabShaderError(path + ": " + (link == std::string::npos ? what : "does not link: " + what.substr(link + 15)));
  }
}

void skin_with_lab_shader(const gpu::ShaderProgram& program, const gpu::MeshBuffers& mesh,
                          std::span<const glm::mat4> matrices, gpu::FeedbackBuffers& feedback,
                          std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
  program.use();
  const glm::mat4 identity(1.0f);
  glUniformMatrix4fv(program.uniform(gpu::skinning_uniform::skinning), static_cast<GLsizei>(matrices.size()), GL_FALSE,
                     glm::value_ptr(matrices[0]));
  glUniformMatrix4fv(program.uniform(gpu::kMeshUniformNames[gpu::u_placement]), 1, GL_FALSE, glm::value_ptr(identity));
  glUniformMatrix4fv(program.uniform(gpu::kMeshUniformNames[gpu::u_view_projection]), 1, GL_FALSE,
                     glm::value_ptr(identity));
  feedback.capture(mesh, positions, normals);
  glUseProgram(0);
  gpu::check_gl("reading skinning.vert back");
}

void try_lab_shader(const std::string& text, const std::string& path, int max_joints) {
  const std::unique_ptr<gpu::GlContext> context = gpu::create_headless_context();
  const gpu::ShaderProgram program = build_lab_shader(text, path, max_joints);
  const Mesh mesh = build_cylinder_mesh(1.0f, 2.0f, 6, 3);
  const SkinWeights weights = cylinder_weights(mesh, CylinderWeights::linear, 2.0f, 1.0f);
  const gpu::MeshBuffers buffers(mesh, weights);
  const std::vector<glm::mat4> matrices(static_cast<std::size_t>(max_joints), glm::mat4(1.0f));
  gpu::FeedbackBuffers feedback;
  std::vector<glm::vec3> positions, normals;
  skin_with_lab_shader(program, buffers, matrices, feedback, positions, normals);
}

}  // namespace skinlab::lab_host
