#pragma once
// The lab's vertex shader (Q28, skinning.vert): the inputs it is compiled with,
// generated here from the project's shader interface (gpu/shader_interface.hpp:
// attribute locations, uniform and captured output names), so a student's shader
// reads what the renderer feeds and cannot drift from it; its stub's marker; and
// building it on the current GL context.
#include <string>
#include <string_view>

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/transform_feedback.hpp"

namespace skinlab::lab_host {

// The declarations placed before skinning.vert's first line (after "#version
// 330 core" and "#define MAX_JOINTS N"): its attributes, uniforms and outputs.
const std::string& lab_shader_inputs();

// The line a stub carries, "#define LAB_NOT_STARTED": the shader is not started.
inline constexpr std::string_view kShaderNotStartedMarker = "LAB_NOT_STARTED";
bool shader_not_started(std::string_view text);

// A shader that does not compile or link: what() is "PATH:LINE: error: ..." (the
// driver's first error, the line the file's own), or "PATH: ..." for a link error.
struct LabShaderError : Error {
  using Error::Error;
};

// `text` (read from `path`, named in errors) compiled for `max_joints` joints and
// linked with tf_position and tf_normal captured by transform feedback, on the
// current context. Throws LabShaderError.
gpu::ShaderProgram build_lab_shader(const std::string& text, const std::string& path, int max_joints);

// `program` (build_lab_shader's) run over `mesh`'s rest vertices with the skinning
// matrices S_j `matrices` (as many as its MAX_JOINTS), placement and view-projection
// the identity: its tf_position and tf_normal read back by transform feedback.
void skin_with_lab_shader(const gpu::ShaderProgram& program, const gpu::MeshBuffers& mesh,
                          std::span<const glm::mat4> matrices, gpu::FeedbackBuffers& feedback,
                          std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals);

// A shader tried before a viewer takes it (the lab worker's child, lab/worker): on
// a headless context of its own, `text` built for `max_joints` joints and run once
// over a small cylinder. Throws LabShaderError; a shader that hangs the driver
// hangs the caller (a child process with a time limit).
void try_lab_shader(const std::string& text, const std::string& path, int max_joints);

}  // namespace skinlab::lab_host
