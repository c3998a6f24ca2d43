#pragma once
// Screenshots of the window: the back buffer just drawn (model and panel), as PNG.
#include <string>

#include <glm/glm.hpp>

#include "gpu/image.hpp"

namespace skinlab::viewer {

// Reads the bound framebuffer of `size` pixels into `scratch` and writes it to
// `path`. Throws Error naming the file when it cannot be written.
void save_screenshot(const std::string& path, glm::ivec2 size, gpu::Image& scratch);

// "skinlab-YYYYMMDD-HHMMSS.png" in the working directory (with -2, -3... when taken).
std::string next_screenshot_path();

}  // namespace skinlab::viewer
