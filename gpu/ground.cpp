#include "gpu/ground.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "gpu/shader_interface.hpp"

namespace skinlab::gpu {

namespace {

float round_cell(float size) {
  // 1, 2 or 5 times a power of ten, near a tenth of the size.
  const float target = std::max(size * 0.1f, 1e-3f);
  const float p = std::pow(10.0f, std::floor(std::log10(target)));
  for (const float m : {1.0f, 2.0f, 5.0f})
    if (m * p >= target) return m * p;
  return 10.0f * p;
}

}  // namespace

Ground ground_under(const Bounds& bounds) {
  Ground g;
  const float size = std::max(bounds.diagonal(), 1e-3f);
  g.height = bounds.min.y - 0.02f * size;
  g.center = {bounds.center().x, bounds.center().z};
  g.half_size = 1.5f * size;
  g.cell = round_cell(size);
  return g;
}

GroundPass::GroundPass() : empty_vao_(generate<VertexArray>(glGenVertexArrays)) {
  ProgramDesc d;
  d.stages = {{GL_VERTEX_SHADER, &shader_source("ground.vert")}, {GL_FRAGMENT_SHADER, &shader_source("ground.frag")}};
  program_ = ShaderProgram(d);
  view_projection_ = program_.uniform(ground_uniform::view_projection);
  height_ = program_.uniform(ground_uniform::height);
  center_ = program_.uniform(ground_uniform::center);
  half_size_ = program_.uniform(ground_uniform::half_size);
  cell_ = program_.uniform(ground_uniform::cell);
  background_ = program_.uniform(ground_uniform::background);
}

void GroundPass::draw(const Ground& g, const glm::mat4& view_projection, const glm::vec3& background) const {
  program_.use();
  glUniformMatrix4fv(view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform1f(height_, g.height);
  glUniform2f(center_, g.center.x, g.center.y);
  glUniform1f(half_size_, g.half_size);
  glUniform1f(cell_, g.cell);
  glUniform3f(background_, background.r, background.g, background.b);
  glBindVertexArray(empty_vao_.get());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

}  // namespace skinlab::gpu
