// Where the inspector opens: the model's footprint on screen counted by hand on
// simple shapes; the dock chosen where it hides least of a footprint; and, drawn
// on an OSMesa context, the inspector at its largest over a lesson step's joint
// and vertex and over the project's cat, at its largest and at the sizes the
// viewer draws it, covering at most a quarter of the model's pixels as the renderer
// draws them (not as the footprint counts them), at 1280 x 800 and 800 x 500.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "app/viewer/inspector_placement.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/screen_footprint.hpp"
#include "app/viewer/start.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/skin/skin.hpp"
#include "gpu/framebuffer.hpp"
#include "tests/viewer/app_pictures.hpp"
#include "tests/viewer/headless_context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

// Two triangles of a square in normalized device coordinates (identity projection).
ScreenFootprint square_footprint(glm::vec2 window, glm::vec2 ndc_min, glm::vec2 ndc_max) {
  ScreenFootprint f(window);
  const glm::vec3 p[] = {
      {ndc_min.x, ndc_min.y, 0}, {ndc_max.x, ndc_min.y, 0}, {ndc_max.x, ndc_max.y, 0}, {ndc_min.x, ndc_max.y, 0}};
  const std::uint32_t i[] = {0, 1, 2, 0, 2, 3};
  f.add_triangles(p, i, glm::mat4(1.0f), {0, 0}, window);
  return f;
}

struct Coverage {
  int model = 0, covered = 0;
};

// The model's surface alone (no ground, skeleton or ghost) as the app's views draw
// it in a window of `window` pixels, and how many of its pixels fall in `r`.
Coverage drawn_coverage(ViewerApp& app, glm::vec2 window, const Rect& r) {
  const gpu::DisplayOptions kept = app.settings().display;
  app.settings().display = gpu::DisplayOptions{.method = kept.method};  // the mesh, shaded
  const glm::ivec2 size(window);
  const gpu::Image image = test::draw_app(app, window);
  app.settings().display = kept;
  const glm::vec3 bg = gpu::FrameSettings{}.background * 255.0f;
  Coverage c;
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const std::uint8_t* px = &image.rgba[4 * (static_cast<std::size_t>(y) * size.x + x)];
      bool model = false;
      for (int k = 0; k < 3; ++k) model |= std::abs(px[k] - bg[k]) > 12.0f;
      if (!model) continue;
      ++c.model;
      c.covered += x + 0.5f >= r.min.x && x + 0.5f <= r.max().x && y + 0.5f >= r.min.y && y + 0.5f <= r.max().y;
    }
  return c;
}

// Where the selected joint or vertex is in the window (one view): projected here.
glm::vec2 selection_point(const ViewerApp& app, glm::vec2 window) {
  const Selection& s = app.selection();
  glm::vec3 p = app.pose().global[static_cast<std::size_t>(std::max(s.index, 0))].translation;
  if (s.kind == Selection::Kind::vertex) {
    std::vector<glm::vec3> positions, normals;
    skin(*app.model(), app.pose(), SkinningMethod::linear_blend, positions, normals);
    p = positions[static_cast<std::size_t>(s.index)];
  }
  const glm::vec4 c = gpu::view_projection_matrix(app.camera(), window.x / window.y) * glm::vec4(p, 1.0f);
  return {(c.x / c.w + 1.0f) * 0.5f * window.x, (1.0f - c.y / c.w) * 0.5f * window.y};
}

std::vector<ModelSlot> slots_of(const char* name) {
  ModelRequest r;
  r.model = name;
  return make_slots({r}, {});
}

}  // namespace

TEST_CASE("footprint: the cells whose centres a projected triangle covers", "[inspector][layout]") {
  // A 40 x 40 window of 4-unit cells; the square from NDC (-0.6, -0.2) to (0.2, 0.6)
  // spans window x 8 to 24 and y 8 to 24 (y down): cell centres 10, 14, 18, 22 on each axis.
  const ScreenFootprint f = square_footprint({40, 40}, {-0.6f, -0.2f}, {0.2f, 0.6f});
  CHECK(f.total() == 16);
  CHECK(f.covered({{0, 0}, {40, 40}}) == 16);
  CHECK(f.covered({{0, 0}, {16, 40}}) == 8);  // centres 10 and 14 across
  CHECK(f.covered({{12, 12}, {4, 4}}) == 1);  // the centre (14, 14)
  CHECK(f.covered({{24, 0}, {16, 40}}) == 0);
  // In a view at (20, 0) of 20 x 40 (a split view's right half): x 24 to 32.
  ScreenFootprint half({40, 40});
  const glm::vec3 p[] = {{-0.6f, -0.2f, 0}, {0.2f, -0.2f, 0}, {0.2f, 0.6f, 0}, {-0.6f, 0.6f, 0}};
  const std::uint32_t i[] = {0, 1, 2, 0, 2, 3};
  half.add_triangles(p, i, glm::mat4(1.0f), {20, 0}, {20, 40});
  CHECK(half.total() == 2 * 4);  // centres 26, 30 across
  CHECK(half.covered({{24, 0}, {16, 40}}) == 8);
}

TEST_CASE("the inspector's dock: where it hides least of the model, never over the selection", "[inspector][layout]") {
  // 1280 x 800, no lesson: free x 380 to 1280, y 0 to 736; an inspector of 300 x 200.
  const LayoutInput in{
      .window = {1280, 800}, .panel = true, .timeline = true, .inspector = true, .inspector_size = {300, 200}};
  using C = InspectorDock::Column;
  // A model over the right half of the window (NDC x 0 to 1, all the height): the
  // left of the free area is clear.
  ScreenFootprint right = square_footprint({1280, 800}, {0.0f, -1.0f}, {1.0f, 1.0f});
  CHECK(choose_inspector_dock(in, right, std::nullopt) == InspectorDock{C::beside_panel, false});
  // Over the whole free area but its top-right corner (x 980 to 1280, y 0 to 200).
  ScreenFootprint most = square_footprint({1280, 800}, {-1.0f, -1.0f}, {2.0f * 980 / 1280 - 1.0f, 1.0f});
  const glm::vec3 p[] = {{0.53125f, -1.0f, 0}, {1.0f, -1.0f, 0}, {1.0f, 0.5f, 0}, {0.53125f, 0.5f, 0}};
  const std::uint32_t i[] = {0, 1, 2, 0, 2, 3};
  most.add_triangles(p, i, glm::mat4(1.0f), {0, 0}, {1280, 800});  // y 200 to 800 right of x 980
  CHECK(choose_inspector_dock(in, most, std::nullopt) == InspectorDock{C::right_edge, false});
  // ... unless the selection is there: then the least covering of the others.
  CHECK(choose_inspector_dock(in, most, glm::vec2(1100, 100)) != InspectorDock{C::right_edge, false});
  // The model over all the window right of the panel (900 x 800: 45,000 cells): the
  // panel's column costs a tenth of that, 4,500. An inspector of 300 x 200 hides
  // 3,750 cells anywhere over the view, less: at the first dock. One of 300 x 400
  // hides 7,500: the panel's column.
  const ScreenFootprint all = square_footprint({1280, 800}, {2.0f * 380 / 1280 - 1.0f, -1.0f}, {1.0f, 1.0f});
  REQUIRE(all.total() == 45000);
  CHECK(choose_inspector_dock(in, all, std::nullopt) == InspectorDock{C::right_edge, false});
  LayoutInput tall = in;
  tall.inspector_size = {300, 400};
  CHECK(choose_inspector_dock(tall, all, std::nullopt) == InspectorDock{C::panel, true});
}

TEST_CASE("the inspector covers at most a quarter of the model as drawn, at any size", "[inspector][lesson]") {
  test::viewer_context();
  const int step = test::lesson_step_titled("Local and global frames");
  for (const glm::vec2 window : {glm::vec2(1280, 800), glm::vec2(800, 500)}) {
    const float aspect = window.x / window.y;
    struct Case {
      const char* model;
      std::vector<std::string> args;
    };
    const std::vector<Case> cases = {
        {"cylinder", {"--lesson", std::to_string(step + 1), "--select", "joint:1"}},
        {"cylinder", {"--lesson", std::to_string(step + 1), "--select", "joint:2"}},
        {"cylinder", {"--frame", "2", "--select", "vertex:820"}},
        {"cat", {"--select", "joint:tail_4"}},
        {"cat", {"--select", "joint:head"}},
        {"cat", {"--select", "joint:spine_mid"}},
        {"cat", {"--select", "vertex:100"}},
    };
    for (const Case& c : cases) {
      ViewerApp app(slots_of(c.model), ViewSettings{});
      app.place_in_window(window);
      apply_start(app, parse_viewer_args(c.args), aspect);
      REQUIRE(app.selection().kind != Selection::Kind::none);
      const glm::vec2 at = selection_point(app, window);
      // Its largest (as placed before the window is first drawn), then as wide and
      // high as the windows the viewer draws for a joint (about 370 x 800) or a
      // vertex (330 x 260), and others.
      for (const glm::vec2 size : {glm::vec2(0), glm::vec2(370, 800), glm::vec2(330, 260), glm::vec2(200, 120),
                                   glm::vec2(450, 300), glm::vec2(300, 500)}) {
        INFO(window.x << "x" << window.y << " " << c.model << " " << c.args.back() << ", inspector " << size.x << "x"
                      << size.y);
        if (size.x > 0.0f) {
          app.set_inspector_size(size);
          app.place_inspector(at);
        }
        const Layout l = app.layout();
        REQUIRE(!l.inspector.empty());
        if (size.x == 0.0f) CHECK(l.inspector.size == l.inspector_bounds.size);
        const Coverage got = drawn_coverage(app, window, l.inspector);
        REQUIRE(got.model > 1000);
        CHECK(got.covered <= 0.25 * got.model);
        CHECK_FALSE((at.x >= l.inspector.min.x && at.x <= l.inspector.max().x && at.y >= l.inspector.min.y &&
                     at.y <= l.inspector.max().y));
        // The footprint the placement counts agrees with what is drawn, roughly.
        const ScreenFootprint f = model_footprint(app);
        CHECK(f.total() * f.cell() * f.cell() == Approx(got.model).epsilon(0.15));
      }
    }
  }
}
