// S's screenshot writer: the pixels read on the render thread, the PNG written on
// another; the file it reports holds the frame, and a write that fails says why,
// naming the file. On an OSMesa context cleared to known colours.
#include <catch2/catch.hpp>

#include "app/viewer/screenshot.hpp"
#include "core/io/image_file.hpp"
#include "gpu/context.hpp"
#include "gpu/gl.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("screenshot writer: the PNG of the frame, written off the render thread", "[screenshot]") {
  const std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(32, 16);
  c->make_current();
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);  // pure red: (255, 0, 0) in every pixel
  glClear(GL_COLOR_BUFFER_BIT);
  const test::ScratchDir dir("screenshot-writer");
  const std::string path = (dir.path() / "shot.png").string();
  ScreenshotWriter writer;
  CHECK(!writer.finished());  // nothing started
  writer.start(path, {32, 16});
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);  // the next frame: it must not reach the file
  glClear(GL_COLOR_BUFFER_BIT);
  writer.wait();
  const auto done = writer.finished();
  REQUIRE(done);
  CHECK(done->first);
  CHECK(done->second == path);
  CHECK(!writer.finished());  // reported once
  const Image image = read_image_file(path);
  REQUIRE(image.width == 32);
  REQUIRE(image.height == 16);
  CHECK(image.rgba[0] == 255);
  CHECK(image.rgba[2] == 0);
  CHECK(image.rgba[(16 * 32 - 1) * 4] == 255);
  // A folder that does not exist: the failure names the file.
  const std::string bad = (dir.path() / "missing" / "shot.png").string();
  writer.start(bad, {32, 16});
  writer.wait();
  const auto failed = writer.finished();
  REQUIRE(failed);
  CHECK(!failed->first);
  CHECK(failed->second.find(bad) != std::string::npos);
}
