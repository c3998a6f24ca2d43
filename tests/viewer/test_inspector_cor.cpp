// A vertex picked in a centres-of-rotation view is reported where that method
// puts it (the inspector, its marker and the printed line read reported_position
// with the view's method): in the DQS | CoR split view of the bent cylinder, a
// click on the CoR half gives CoR's position of the vertex, not its LBS one.
#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "app/viewer/picking.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/analysis/inspection.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/skin.hpp"
#include "gpu/camera.hpp"
#include "gpu/framebuffer.hpp"
#include "tests/viewer/headless_context.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("a vertex picked in the cor half is reported at cor's position", "[inspector][centres_of_rotation]") {
  test::viewer_context();
  ModelRequest r;
  r.model = "cylinder";
  r.cylinder.weights = CylinderWeights::smooth;
  ViewSettings view;
  view.split = true;
  view.split_left = SkinningMethod::dual_quaternion;
  view.split_right = SkinningMethod::centres_of_rotation;
  view.display.skeleton = false;
  view.show_panel = false;
  ViewerApp app(make_slots({r}, {}), view);
  const glm::ivec2 window(1000, 500);
  app.select(0, 2.0f);
  REQUIRE(app.model());
  const Model& model = *app.model();
  Player& player = *app.player();
  player.play(model.find_clip("bend"));
  player.seek_frame(3.0);  // 90 degrees
  player.set_playing(false);
  app.update(0.0);
  gpu::Framebuffer fb(window.x, window.y, 1);
  fb.bind();
  app.render(window);  // cor's centres, computed at once for this small model
  REQUIRE(app.cor_drawable());
  std::vector<glm::vec3> cor, lbs, n;
  const CentresSource viewer_centres = app.centres_precompute().source();
  skin(model, app.pose(), SkinningMethod::centres_of_rotation, cor, n, nullptr,
       skinning_centres(viewer_centres, model, app.pose(), SkinningMethod::centres_of_rotation).get());
  skin(model, app.pose(), SkinningMethod::linear_blend, lbs, n);
  // The vertex cor moves furthest from where LBS puts it (at the elbow), clicked where the CoR half draws it.
  std::size_t target = 0;
  for (std::size_t v = 0; v < cor.size(); ++v)
    if (glm::length(cor[v] - lbs[v]) > glm::length(cor[target] - lbs[target])) target = v;
  int count = 0;
  const auto views = app.views(window, count);
  REQUIRE(count == 2);
  const glm::vec2 half(views[1].size);
  const glm::mat4 vp = gpu::projection_matrix(app.camera(), half.x / half.y) * gpu::view_matrix(app.camera());
  glm::vec2 at;
  REQUIRE(project_to_screen(vp, cor[target], half, at));
  const Selection s = pick(app, at + glm::vec2(static_cast<float>(views[1].origin.x), 0.0f), glm::vec2(window));
  REQUIRE(s.kind == Selection::Kind::vertex);
  CHECK(s.view_method == SkinningMethod::centres_of_rotation);
  const auto v = static_cast<std::size_t>(s.index);
  INFO("target " << target << ", picked " << v << ", cor - lbs " << glm::length(cor[v] - lbs[v]));
  REQUIRE(glm::length(cor[v] - lbs[v]) > 0.05f);  // a vertex where the methods differ
  const auto centres = viewer_centres.find_model_centres(model);
  REQUIRE(centres);
  VertexReport report;
  inspect_vertex(model, app.pose(), v, report, centres->centres);
  REQUIRE(report.methods[SkinningMethod::centres_of_rotation].valid);
  CHECK(glm::length(reported_position(report, s.view_method) - cor[v]) < 1e-4f);
  REQUIRE(report.has_centre);
  CHECK(report.centre == centres->centres[v]);
  // The DQS half: DQS's position; a report without centres falls back to LBS's.
  CHECK(reported_position(report, SkinningMethod::dual_quaternion) ==
        report.methods[SkinningMethod::dual_quaternion].cpu);
  VertexReport without;
  inspect_vertex(model, app.pose(), v, without);
  CHECK_FALSE(without.methods[SkinningMethod::centres_of_rotation].valid);
  CHECK(reported_position(without, SkinningMethod::centres_of_rotation) ==
        without.methods[SkinningMethod::linear_blend].cpu);
}
