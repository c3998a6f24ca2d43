#pragma once
// What the viewer's state draws, for the tests that look at its pixels: a lesson step
// found by its title, the app's frame rendered off screen, a pixel of it.
#include <cstdint>
#include <cstring>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "app/viewer/lesson.hpp"
#include "app/viewer/viewer_app.hpp"
#include "gpu/framebuffer.hpp"

namespace skinlab::test {

inline int lesson_step_titled(const char* title) {
  for (int i = 0; i < viewer::lesson_step_count(); ++i)
    if (std::strcmp(viewer::lesson_step(i).title, title) == 0) return i;
  FAIL("no lesson step titled " << title);
  return -1;
}

// The frame app.render draws into a window of `window` pixels (on the current context).
inline gpu::Image draw_app(viewer::ViewerApp& app, glm::vec2 window) {
  const glm::ivec2 size(window);
  gpu::Framebuffer fb(size.x, size.y, 1);
  fb.bind();
  app.render(size);
  gpu::Image image;
  fb.read_back(image);
  return image;
}

// Pixel (x, y) of `image` (y down from the top row, as read back), RGB in 0..1.
inline glm::vec3 pixel_of(const gpu::Image& image, int x, int y) {
  const std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                           static_cast<std::size_t>(x))];
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

}  // namespace skinlab::test
