// The centres of rotation computed on a worker thread (centres_precompute.hpp):
// the window's thread is told "not ready" at once, the progress climbs, the
// finished computation is announced once and is in the precompute's cache, for
// its sigma; meanwhile the views draw the method shown before cor, then cor, about
// those centres. Waits on the worker's completion (polled), never on a fixed delay.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "app/viewer/viewer_app.hpp"
#include "core/model/cylinder.hpp"
#include "core/skin/centres_cache.hpp"
#include "gpu/framebuffer.hpp"
#include "tests/viewer/headless_context.hpp"
#include "tests/viewer/wait_until.hpp"

using namespace skinlab;
using namespace skinlab::viewer;
using skinlab::test::wait_until;

namespace {

// A cylinder no other test builds (its centres are new to the app's cache).
CylinderParams fresh_cylinder(int samples_around) {
  CylinderParams p;
  p.weights = CylinderWeights::smooth;
  p.samples_around = samples_around;
  p.samples_along = 31;
  return p;
}

}  // namespace

TEST_CASE("the centres are computed on a worker, announced once, and kept in its cache",
          "[viewer][centres_of_rotation]") {
  const Model model = make_cylinder(fresh_cylinder(37));
  CentresPrecompute pre(0.3f);
  pre.background_vertices = 0;  // this small model on the worker too
  CHECK_FALSE(pre.ready(model, "tube"));
  CHECK(pre.running());
  int last_percent = 0;
  std::optional<std::string> finished;
  wait_until(
      [&] {
        const int p = pre.percent();
        CHECK(p >= last_percent);
        CHECK(p <= 100);
        last_percent = p;
        finished = pre.take_finished();
      },
      [&] { return finished.has_value(); });
  CHECK(*finished == "tube");
  CHECK_FALSE(pre.take_finished());  // once
  CHECK(pre.ready(model, "tube"));
  CHECK_FALSE(pre.running());
  const auto cached = pre.source().find_model_centres(model);
  REQUIRE(cached);
  CHECK(pre.source().cache->find_model_centres(model, 0.3f) == cached);  // for the sigma it was given
  CHECK_FALSE(pre.source().cache->find_model_centres(model, kDefaultCorSigma));
  const CentresOfRotation direct =
      compute_centres_of_rotation(model.mesh.positions, model.weights, model.mesh, model.weights, 0.3f, 1);
  CHECK(cached->centres == direct.centres);
}

TEST_CASE("a small model's centres are computed at once and announced", "[viewer][centres_of_rotation]") {
  const Model model = make_cylinder(fresh_cylinder(39));
  CentresPrecompute pre;  // 20k vertices and more on the worker; this has 1,240
  CHECK(pre.ready(model, "small"));
  CHECK_FALSE(pre.running());
  CHECK(pre.take_finished() == std::optional<std::string>("small"));
  CHECK(pre.source().find_model_centres(model));
}

TEST_CASE("cor draws the method shown before until its centres are ready", "[viewer][centres_of_rotation]") {
  test::viewer_context();
  ModelRequest r;
  r.model = "cylinder";
  ViewSettings view;
  view.display.method = SkinningMethod::dual_quaternion;
  view.cor_sigma = 0.3f;  // --cor-sigma 0.3
  ViewerApp app(make_slots({r}, {}), view);
  app.select(0, 1.0f);
  app.rebuild_cylinder(fresh_cylinder(41), 1.0f);
  REQUIRE(app.model());
  app.centres_precompute().background_vertices = 0;
  gpu::Framebuffer fb(64, 64, 1);
  fb.bind();
  app.render({64, 64});  // by DQS: the method before cor
  for (const bool split : {false, true}) {
    INFO((split ? "split view DQS | CoR" : "one view"));
    if (split) {
      app.rebuild_cylinder(fresh_cylinder(43), 1.0f);  // new centres to wait for
      app.settings().display.method = SkinningMethod::linear_blend;
      app.render({64, 64});
      app.settings().split = true;
      app.settings().split_left = SkinningMethod::dual_quaternion;
      app.settings().split_right = SkinningMethod::centres_of_rotation;
    } else {
      app.settings().display.method = SkinningMethod::centres_of_rotation;
    }
    app.render({64, 64});
    CHECK_FALSE(app.cor_drawable());
    int count = 0;
    auto views = app.views({64, 64}, count);
    const SkinningMethod before = split ? SkinningMethod::linear_blend : SkinningMethod::dual_quaternion;
    CHECK(views[split ? 1 : 0].display.method == before);
    wait_until([&] { app.render({64, 64}); }, [&] { return app.cor_drawable(); });
    views = app.views({64, 64}, count);
    CHECK(views[split ? 1 : 0].display.method == SkinningMethod::centres_of_rotation);
    CHECK(app.draw_refusal().empty());
    // Drawn about the precompute's centres, for the app's sigma.
    REQUIRE(app.render_model()->held_centres());
    CHECK(app.render_model()->held_centres() ==
          app.centres_precompute().source().find_model_centres(*app.model()).get());
    CHECK(app.render_model()->held_centres()->sigma == 0.3f);
  }
}
