// Q28: the student's vertex shader, skinning.vert, run on the GPU path as the
// project's tests run it: on an OSMesa context, each rest vertex drawn once as a
// point and its tf_position and tf_normal read back by transform feedback, held
// to the reference's CPU linear blend skinning (core's LinearBlendSkinningJob) of
// the same matrices. All of it runs in the question's child process, so a shader
// that hangs the driver is timed out there.
#include <map>
#include <memory>

#include <glm/gtc/type_ptr.hpp>

#include "core/model/cylinder.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "gpu/context.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/shader_interface.hpp"
#include "gpu/transform_feedback.hpp"
#include "lab/grader/case_data.hpp"
#include "lab/grader/grader.hpp"
#include "lab/grader/mistakes.hpp"
#include "lab/grader/skinning_cases.hpp"
#include "lab/host/lab_shader.hpp"
#include "lab/reference/lab_reference.hpp"
#include "lab/reference/lab_types.hpp"

namespace skinlab::grader {

namespace {

constexpr int kJoints = 6;  // MAX_JOINTS of every case: unused joints are the identity

// One skinning input: the rest mesh (normals too), its weights, the matrices S_j.
struct ShaderInput {
  Mesh mesh;
  SkinWeights weights;
  std::vector<glm::mat4> matrices;
};

// The context and the programs built on it, once per process.
class ShaderBench {
 public:
  ShaderBench() : context_(gpu::create_headless_context()) {}

  // Builds `text` once; throws lab_host::LabShaderError.
  const gpu::ShaderProgram& program(const std::string& text, const std::string& path) {
    context_->make_current();  // another context of the process may be current (a test's)
    auto it = programs_.find(text);
    if (it == programs_.end()) it = programs_.emplace(text, lab_host::build_lab_shader(text, path, kJoints)).first;
    return it->second;
  }

  void skin(const gpu::ShaderProgram& program, const ShaderInput& in, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals) {
    context_->make_current();
    const gpu::MeshBuffers buffers(in.mesh, in.weights);
    gpu::FeedbackBuffers feedback;
    lab_host::skin_with_lab_shader(program, buffers, in.matrices, feedback, positions, normals);
  }

 private:
  std::unique_ptr<gpu::GlContext> context_;
  std::map<std::string, gpu::ShaderProgram> programs_;
};

ShaderBench& bench() {
  static ShaderBench b;
  return b;
}

Output shader_output(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                     const ShaderInput& in) {
  Output out;
  out.add_count("number of vertices", positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const std::string at = "rest " + format(in.mesh.positions[v]);
    out.add("vertex " + std::to_string(v) + " tf_position", positions[v], kPositionTolerance, at);
    out.add("vertex " + std::to_string(v) + " tf_normal", v < normals.size() ? normals[v] : glm::vec3(NAN), 1e-4,
            "rest normal " + format(in.mesh.normals[v]));
  }
  return out;
}

// A case's run: the reference's table has no shader, so the CPU answers for it.
Case shader_case(std::string name, std::string input, ShaderInput in) {
  return {std::move(name), std::move(input), [in](const LabFunctions& t, const Calls& call) {
            std::vector<glm::vec3> positions(in.mesh.vertex_count()), normals(in.mesh.vertex_count());
            if (t.skinning_vert.empty()) {
              LinearBlendSkinningJob job{
                  in.mesh.positions, in.mesh.normals, in.weights.joints, in.weights.weights, in.matrices,
                  positions,         normals};
              job.run();
            } else {
              const std::string path = t.skinning_vert_path.empty() ? "skinning.vert" : t.skinning_vert_path;
              const gpu::ShaderProgram& program = bench().program(t.skinning_vert, path);
              call.run("skinning.vert", [&] {
                bench().skin(program, in, positions, normals);
                return 0;
              });
            }
            return shader_output(positions, normals, in);
          }};
}

std::vector<glm::mat4> matrices_of(const ::lab::skeleton_geometry& s) {
  std::vector<glm::mat4> m(kJoints, glm::mat4(1.0f));
  for (std::size_t j = 0; j < s.size() && j < m.size(); ++j) m[j] = to_mat4(lab_reference::to_core(s[j]));
  return m;
}

ShaderInput cylinder_input(const std::vector<::lab::vertex_weight_parameter>* weights,
                           const ::lab::skeleton_geometry& s) {
  ShaderInput in;
  in.mesh = build_cylinder_mesh(4, 50, 12, 10);
  const ::lab::mesh_skinned lab_mesh = lab_reference::to_lab(in.mesh);
  in.weights = lab_reference::to_core(weights ? *weights : lab_reference::rigid_weights(lab_mesh, 50));
  in.matrices = matrices_of(s);
  return in;
}

std::vector<Case> shader_cases() {
  std::vector<Case> cases;
  cases.push_back(shader_case("the sheet's figure 4 (rigid weights, joint 1 at 60 degrees)",
                              "the cylinder of radius 4, length 50, 12 around, 10 rings",
                              cylinder_input(nullptr, sheet_bend(2).binded)));
  CaseRandom random(28);
  const RandomSkin skin =
      random_skin(random, static_cast<int>(build_cylinder_mesh(4, 50, 12, 10).vertex_count()), kJoints);
  cases.push_back(shader_case("random weights over six joints, random rigid frames",
                              "the same cylinder, six random influences a vertex, S " + describe(skin.binded),
                              cylinder_input(&skin.mesh.weights, skin.binded)));
  return cases;
}

QuestionResult grade_shader(const Question& question, const GradeContext& context, lab_host::ChildChannel* channel) {
  const LabFunctions& student = *context.student;
  QuestionResult r;
  if (student.skinning_vert_path.empty() || lab_host::shader_not_started(student.skinning_vert)) {
    r.status = QuestionStatus::not_started;
    r.hint = student.skinning_vert_path.empty()
                 ? "the lab folder has no skinning.vert: copy lab/student/skinning.vert there"
                 : "write main() in skinning.vert, then remove its line #define LAB_NOT_STARTED";
    return r;
  }
  if (channel) channel->step("building skinning.vert");
  try {
    if (channel) channel->entering("skinning.vert (compiling)");
    bench().program(student.skinning_vert, student.skinning_vert_path);
    if (channel) channel->left();
  } catch (const lab_host::LabShaderError& e) {
    r.status = QuestionStatus::fail;
    r.case_name = "building skinning.vert";
    r.case_input = "#version 330 core, MAX_JOINTS " + std::to_string(kJoints) + ", the inputs of docs/lab.md";
    r.expected = "a shader that compiles and links";
    r.got = e.what();
    r.hint = "the driver's first error, at the file's own line";
    return r;
  }
  return grade_cases(question, shader_cases(), context, channel);
}

}  // namespace

std::vector<Question> shader_questions() {
  return {{"Q28", "skinning.vert on the GPU (OSMesa, transform feedback) against the CPU reference, six influences",
           "skinning.vert", "skinning.vert",
           "blended = sum of the six weights[i] * u_skinning[joints[i]]; tf_position = (blended * vec4(a_position, "
           "1)).xyz, "
           "tf_normal = normalize(mat3(blended) * a_normal)",
           nullptr, nullptr, shader_mistakes(), grade_shader}};
}

}  // namespace skinlab::grader
