#pragma once
// Screenshots of the window: the back buffer just drawn (model and panel), as PNG.
#include <future>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "gpu/image.hpp"

namespace skinlab::viewer {

// Reads the bound framebuffer of `size` pixels into `scratch` and writes it to
// `path`. Throws Error naming the file when it cannot be written.
void save_screenshot(const std::string& path, glm::ivec2 size, gpu::Image& scratch);

// S: the pixels are read on the render thread (a copy of the frame), the PNG is
// encoded and written on a worker thread, so the view does not stall.
class ScreenshotWriter {
 public:
  ScreenshotWriter() = default;
  ~ScreenshotWriter();
  ScreenshotWriter(const ScreenshotWriter&) = delete;
  ScreenshotWriter& operator=(const ScreenshotWriter&) = delete;
  // Reads the bound framebuffer now and starts writing it to `path` (after the
  // previous one, if that is still being written).
  void start(const std::string& path, glm::ivec2 size);
  // Once the write started last has ended: "saved PATH", or why it failed (first
  // = true for success). Empty while it runs or when nothing new ended.
  std::optional<std::pair<bool, std::string>> finished();
  // Blocks until the write started last has ended (for exit and tests).
  void wait() const {
    if (job_.valid()) job_.wait();
  }

 private:
  std::future<std::pair<bool, std::string>> job_;
};

// FOLDER/skinlab-YYYYMMDD-HHMMSS.png (with -2, -3... when taken); S passes
// screenshot_folder() (pictures_folder.hpp), so the path is absolute.
std::string next_screenshot_path(const std::string& folder);

}  // namespace skinlab::viewer
