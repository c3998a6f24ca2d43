#include "app/viewer/screenshot.hpp"

#include <ctime>
#include <filesystem>

#include "core/io/image_file.hpp"
#include "gpu/framebuffer.hpp"

namespace skinlab::viewer {

void save_screenshot(const std::string& path, glm::ivec2 size, gpu::Image& scratch) {
  gpu::read_pixels(size.x, size.y, scratch);
  write_png(path, scratch);
}

std::string next_screenshot_path() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  std::string path = std::string("skinlab-") + stamp + ".png";
  for (int n = 2; std::filesystem::exists(path); ++n) path = std::string("skinlab-") + stamp + "-" + std::to_string(n) + ".png";
  return path;
}

}  // namespace skinlab::viewer
