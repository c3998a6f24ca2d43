#include "app/viewer/screenshot.hpp"

#include <chrono>
#include <ctime>
#include <exception>
#include <filesystem>
#include <utility>

#include "core/io/image_file.hpp"
#include "gpu/framebuffer.hpp"

namespace skinlab::viewer {

void save_screenshot(const std::string& path, glm::ivec2 size, gpu::Image& scratch) {
  gpu::read_pixels(size.x, size.y, scratch);
  write_png(path, scratch);
}

ScreenshotWriter::~ScreenshotWriter() { wait(); }  // the file is whole before the viewer exits

void ScreenshotWriter::start(const std::string& path, glm::ivec2 size) {
  gpu::Image image;
  gpu::read_pixels(size.x, size.y, image);
  if (job_.valid()) job_.wait();
  job_ = std::async(std::launch::async, [path, image = std::move(image)]() -> std::pair<bool, std::string> {
    try {
      write_png(path, image);
      return {true, path};
    } catch (const std::exception& e) {
      return {false, e.what()};
    }
  });
}

std::optional<std::pair<bool, std::string>> ScreenshotWriter::finished() {
  if (!job_.valid() || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  return job_.get();
}

std::string next_screenshot_path(const std::string& folder) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  const std::filesystem::path dir(folder);
  std::string path = (dir / (std::string("skinlab-") + stamp + ".png")).string();
  for (int n = 2; std::filesystem::exists(path); ++n)
    path = (dir / (std::string("skinlab-") + stamp + "-" + std::to_string(n) + ".png")).string();
  return path;
}

}  // namespace skinlab::viewer
