#pragma once
// The tests' one off-screen context (OSMesa, 3.3 core), shared by the test cases
// of a process, and the models every GPU-vs-CPU test goes through.
#include <string>
#include <vector>

#include "core/io/model_loader.hpp"
#include "gpu/headless.hpp"

namespace skinlab::test {

gpu::HeadlessRenderer& headless();

struct ModelCase {
  std::string label;
  ModelRequest request;
};

// Every model the project can load: the cylinder in each weight mode, the
// course's cat (when SKINLAB_TP_CAT names it), and the others as they arrive.
std::vector<ModelCase> loadable_models();

// The pixel (column, row from the top) where world point p lands in a frame drawn with `s`.
glm::ivec2 project(const gpu::FrameSettings& s, const glm::vec3& p);

}  // namespace skinlab::test
