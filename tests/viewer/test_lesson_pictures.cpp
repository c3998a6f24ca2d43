// Lesson steps that show their point, measured in the pixels they draw on an OSMesa
// context at 1280 x 800 and 800 x 500 (steps found by title: their numbers move):
// - "Skinning" (rigid weights): seen along the axis the joint turns about, the band
//   of triangles joining the two halves is torn open into a wedge, and that band,
//   coloured between the two joints' colours, covers at least 0.5 % of the free area
//   (about 1 % drawn: a wedge some 90 pixels deep at 1280 x 800);
// - "The blink": the eyes are large (at least 0.5 % of the free area: about 1.2 %
//   drawn), and at least 40 % of their pixels change between lids shut and open
//   (about 70 %; the whole cat framed, as the step was: 0.24 %, 35 % changing);
// - "DQS against CoR": the two halves' silhouettes of the elbow differ in at least
//   2 % of a half's pixels above the lesson window (2.7 % drawn; the step as it
//   was, the whole elbow at 1.6 tube radii with a band of 10, 1.2 %).
#include <catch2/catch.hpp>

#include <cstring>

#include "app/viewer/lesson.hpp"
#include "app/viewer/screen_footprint.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/skin/skin.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/palette.hpp"
#include "tests/viewer/app_pictures.hpp"
#include "tests/viewer/headless_context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

std::vector<ModelSlot> cylinder_slot() {
  ModelRequest r;
  r.model = "cylinder";
  return make_slots({r}, {});
}

bool background(const glm::vec3& p) {
  const glm::vec3 bg = gpu::FrameSettings{}.background;
  return glm::all(glm::lessThan(glm::abs(p - bg), glm::vec3(12.0f / 255.0f)));
}

// Where `p` falls between colours `c0` (t = 0) and `c1` (t = 1), lit as mesh.frag
// lights a surface: s * mix(c0, c1, t) + a white highlight h. Subtracting the green
// channel takes h away; the ratio of red to blue then gives t whatever s. Negative
// when the pixel is too dark to say.
float colour_mix(const glm::vec3& p, const glm::vec3& c0, const glm::vec3& c1) {
  const glm::vec2 a(c0.r - c0.g, c0.b - c0.g), b = glm::vec2(c1.r - c1.g, c1.b - c1.g) - a;
  const glm::vec2 q(p.r - p.g, p.b - p.g);
  if (std::abs(q.x) + std::abs(q.y) < 0.12f) return -1.0f;
  // q = s (a + t b): q.x (a.y + t b.y) = q.y (a.x + t b.x).
  const float den = q.y * b.x - q.x * b.y;
  return std::abs(den) < 1e-6f ? -1.0f : (q.x * a.y - q.y * a.x) / den;
}

}  // namespace

TEST_CASE("lesson, rigid skinning: the torn band between the halves, seen along the joint's axis",
          "[lesson][pictures]") {
  test::viewer_context();
  for (const glm::vec2 window : {glm::vec2(1280, 800), glm::vec2(800, 500)}) {
    INFO(window.x << "x" << window.y);
    ViewerApp app(cylinder_slot(), ViewSettings{});
    app.place_in_window(window);
    apply_lesson_step(app, test::lesson_step_titled("Skinning"), window.x / window.y);
    REQUIRE(app.cylinder_params().weights == CylinderWeights::rigid);
    CHECK_FALSE(app.settings().display.bind_ghost);
    // Looking along the axis joint 1 turns about (x): the camera's direction is +-x.
    const glm::vec3 eye = app.camera().target - gpu::eye_position(app.camera());
    CHECK(std::abs(glm::normalize(eye).x) > 0.98f);
    const gpu::Image image = test::draw_app(app, window);
    const Rect free = app.layout().free;
    const glm::vec3 c0 = gpu::joint_colour(0), c1 = gpu::joint_colour(1);
    int band = 0;
    for (int y = static_cast<int>(free.min.y); y < static_cast<int>(free.max().y); ++y)
      for (int x = static_cast<int>(free.min.x); x < static_cast<int>(free.max().x); ++x) {
        const float t = colour_mix(test::pixel_of(image, x, y), c0, c1);
        band += t > 0.2f && t < 0.8f;
      }
    INFO(band << " pixels of the band, free area " << free.size.x * free.size.y);
    CHECK(band >= 0.005f * free.size.x * free.size.y);
  }
}

TEST_CASE("lesson, the blink: the eyes large, and shut and open differ there", "[lesson][pictures]") {
  test::viewer_context();
  for (const glm::vec2 window : {glm::vec2(1280, 800), glm::vec2(800, 500)}) {
    INFO(window.x << "x" << window.y);
    ViewerApp app(cylinder_slot(), ViewSettings{});
    app.place_in_window(window);
    apply_lesson_step(app, test::lesson_step_titled("The blink"), window.x / window.y);
    REQUIRE(app.can_blink());
    REQUIRE(app.animation().held_blink == 1.0f);
    const gpu::Image shut = test::draw_app(app, window);
    app.animation().held_blink = 0.0f;
    app.update(0.0);
    const gpu::Image open = test::draw_app(app, window);
    // The eyes: the skin of the joints named eye_L and eye_R, projected as drawn (open).
    const Model& m = *app.model();
    std::vector<int> eyes;
    for (const char* name : {"eye_L", "eye_R"}) eyes.push_back(m.skeleton.find(name));
    REQUIRE(eyes[0] >= 0);
    REQUIRE(eyes[1] >= 0);
    std::vector<glm::vec3> positions, normals;
    skin(m, app.pose(), SkinningMethod::linear_blend, positions, normals);
    std::vector<std::uint32_t> triangles;
    const std::vector<std::size_t> eye_vertices = vertices_weighted_to(m.weights, eyes);
    std::vector<bool> on_eye(positions.size(), false);
    for (const std::size_t v : eye_vertices) on_eye[v] = true;
    for (std::size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3)
      if (on_eye[m.mesh.indices[t]] && on_eye[m.mesh.indices[t + 1]] && on_eye[m.mesh.indices[t + 2]])
        triangles.insert(triangles.end(), m.mesh.indices.begin() + static_cast<long>(t),
                         m.mesh.indices.begin() + static_cast<long>(t) + 3);
    ScreenFootprint eye_area(window, 1.0f);
    eye_area.add_triangles(positions, triangles, gpu::view_projection_matrix(app.camera(), window.x / window.y), {0, 0},
                           window);
    int differ = 0, area = 0;
    for (int y = 0; y < shut.height; ++y)
      for (int x = 0; x < shut.width; ++x) {
        if (eye_area.covered({{static_cast<float>(x), static_cast<float>(y)}, {1.0f, 1.0f}}) == 0) continue;
        ++area;
        const glm::vec3 d = glm::abs(test::pixel_of(shut, x, y) - test::pixel_of(open, x, y));
        differ += std::max({d.r, d.g, d.b}) > 24.0f / 255.0f;
      }
    const Rect free = app.layout().free;
    INFO(area << " eye pixels, " << differ << " differ; free area " << free.size.x * free.size.y);
    CHECK(area >= 0.005f * free.size.x * free.size.y);
    CHECK(differ >= 0.4f * area);
  }
}

TEST_CASE("lesson, DQS against CoR: the elbow's silhouettes differ", "[lesson][pictures]") {
  test::viewer_context();
  for (const glm::vec2 window : {glm::vec2(1280, 800), glm::vec2(800, 500)}) {
    INFO(window.x << "x" << window.y);
    ViewerApp app(cylinder_slot(), ViewSettings{});
    app.place_in_window(window);
    apply_lesson_step(app, test::lesson_step_titled("DQS against CoR"), window.x / window.y);
    REQUIRE(app.settings().split);
    REQUIRE(app.settings().split_left == SkinningMethod::dual_quaternion);
    REQUIRE(app.settings().split_right == SkinningMethod::centres_of_rotation);
    app.settings().display.skeleton = false;  // the surfaces' silhouettes only
    const gpu::Image image = test::draw_app(app, window);
    REQUIRE(app.cor_drawable());
    int count = 0;
    const auto views = app.views(glm::ivec2(window), count);
    REQUIRE(count == 2);
    const glm::ivec2 left = views[0].origin, right = views[1].origin, size = views[0].size;
    REQUIRE(views[1].size == size);
    // The part above the lesson window and the timeline, in each half.
    const int top_rows = static_cast<int>(app.layout().free.size.y);
    int differ = 0, pixels = 0;
    for (int y = 0; y < top_rows; ++y)
      for (int x = 0; x < size.x; ++x) {
        ++pixels;
        differ += background(test::pixel_of(image, left.x + x, y)) != background(test::pixel_of(image, right.x + x, y));
      }
    INFO(differ << " of " << pixels << " pixels differ between the silhouettes");
    CHECK(differ >= 0.02 * pixels);
  }
}
