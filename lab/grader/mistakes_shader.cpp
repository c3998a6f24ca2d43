// Q28's known mistakes: skinning.vert written wrong, each the solution's shader
// with one change (run on the GPU like the student's, in the same child process).
#include <string>
#include <utility>
#include <vector>

#include "lab/grader/mistakes.hpp"

namespace skinlab::grader {

namespace {

// The right shader, with the places the mistakes change.
constexpr const char* kShader = R"(
void main() {
  int joints[6] = int[6](a_joints_a.x, a_joints_a.y, a_joints_a.z, a_joints_a.w, a_joints_b.x, a_joints_b.y);
  float weights[6] = float[6](a_weights_a.x, a_weights_a.y, a_weights_a.z, a_weights_a.w, a_weights_b.x, a_weights_b.y);
  mat4 blended = mat4(0.0);
  for (int i = 0; i < 6; ++i) blended += weights[i] * u_skinning[joints[i]];
  vec4 position = blended * vec4(a_position, 1.0);
  tf_position = position.xyz;
  tf_normal = normalize(mat3(blended) * a_normal);
  gl_Position = u_view_projection * u_placement * position;
}
)";

// The mistakes' shaders, each kShader with one change, made once (the tables point at them).
enum ShaderVariant { transposed, four_influences, point_as_direction, normal_not_skinned, kShaderVariants };

const std::string& shader(ShaderVariant v) {
  static const std::vector<std::string> texts = [] {
    const std::pair<const char*, const char*> changes[kShaderVariants] = {
        {"u_skinning[joints[i]]", "transpose(u_skinning[joints[i]])"},
        {"i < 6; ++i) blended", "i < 4; ++i) blended"},
        {"vec4(a_position, 1.0)", "vec4(a_position, 0.0)"},
        {"normalize(mat3(blended) * a_normal)", "a_normal"},
    };
    std::vector<std::string> out;
    for (const auto& [from, to] : changes) {
      std::string text = kShader;
      out.push_back(text.replace(text.find(from), std::string(from).size(), to));
    }
    return out;
  }();
  return texts[v];
}

template <ShaderVariant V>
void use_shader(LabFunctions& t) {
  t.skinning_vert = shader(V);
}

}  // namespace

std::vector<Mistake> shader_mistakes() {
  return {
      {"matrices_transposed",
       "each S_j transposed: GLSL's mat4 is column-major as glm's, so u_skinning[j] is S_j "
       "as uploaded, and S_j * vec4(p0, 1) applies it",
       use_shader<transposed>},
      {"only_four_influences",
       "influences 4 and 5 left out: a vertex has six, a_joints_b and a_weights_b hold the "
       "last two",
       use_shader<four_influences>},
      {"point_as_direction", "vec4(a_position, 0.0): a point has w = 1, or the translations t_j are lost",
       use_shader<point_as_direction>},
      {"normal_not_skinned",
       "tf_normal left as the rest normal: it turns with the blended matrix, "
       "normalize(mat3(blended) * a_normal) (the sheet's fill_normal, on the GPU)",
       use_shader<normal_not_skinned>},
  };
}

}  // namespace skinlab::grader
