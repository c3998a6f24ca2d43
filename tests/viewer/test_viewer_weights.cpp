// Weights without painting in the viewer (issue 30): the explicit cache that keeps
// computed weights per model and method (app/common/computed_weights.hpp), their
// computation for the views at once or on a worker (weights_precompute.hpp), the
// command line's --weights and --split-weights, and the views drawing either set:
// one view with the chosen set, a weights split with its two, each half what a
// half-wide window draws with that set alone. Waits on the worker's completion
// (polled), never on a fixed delay.
#include <catch2/catch.hpp>

#include "app/common/computed_weights.hpp"
#include "app/common/usage_error.hpp"
#include "app/viewer/viewer_app.hpp"
#include "core/model/cylinder.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/image.hpp"
#include "tests/viewer/headless_context.hpp"
#include "tests/viewer/image_columns.hpp"
#include "tests/viewer/wait_until.hpp"

using namespace skinlab;
using namespace skinlab::viewer;
using skinlab::test::columns;
using skinlab::test::wait_until;

namespace {

constexpr WeightSet kOwn{}, kHeat{WeightMethod::heat}, kGeodesic{WeightMethod::geodesic};

// The weights core/rig computes, on one thread: what every cached or viewer copy must equal.
SkinWeights direct(const Model& m, WeightMethod method) {
  return compute_weights(m.mesh, m.skeleton.parents, m.bind_global, method, 1).weights;
}

bool same_weights(const SkinWeights& a, const SkinWeights& b) { return a.joints == b.joints && a.weights == b.weights; }

// A cylinder no other test computes weights for.
Model tube(int samples_around, CylinderWeights mode = CylinderWeights::linear) {
  CylinderParams p;
  p.samples_around = samples_around;
  p.samples_along = 12;
  p.weights = mode;
  return make_cylinder(p);
}

std::vector<ModelSlot> slots(const char* name) {
  ModelRequest r;
  r.model = name;
  return make_slots({r}, {});
}

// The project's cat at rest, weight-coloured, drawn by `view` into a framebuffer of `size`.
gpu::Image cat_frame(ViewSettings view, glm::ivec2 size, const Model** shown = nullptr) {
  view.bind_pose = true;
  ViewerApp app(slots("cat"), view);
  app.select(0, float(size.x) / float(size.y));
  REQUIRE(app.model());
  gpu::Framebuffer fb(size.x, size.y, 1);
  fb.bind();
  app.render(size);
  const ViewHalves wanted = view_halves(app.settings()), drawn = app.drawn_halves();
  CHECK(drawn.halves[0].weights == wanted.halves[0].weights);  // a cat computes at once
  CHECK(drawn.halves[1].weights == wanted.halves[1].weights);
  if (shown) *shown = app.model();
  gpu::Image image;
  fb.read_back(image);
  return image;
}

ViewSettings weight_colours() {
  ViewSettings view;
  view.display = gpu::DisplayOptions{};  // the mesh alone
  view.display.colouring = gpu::Colouring::weights;
  return view;
}

}  // namespace

TEST_CASE("the weights cache: computed once per model and method, what core/rig computes", "[weights]") {
  const Model a = tube(17);
  const WeightsCache cache;
  const auto heat = computed_weights(a, WeightMethod::heat, &cache);
  CHECK(same_weights(heat->weights, direct(a, WeightMethod::heat)));  // any thread count: the same bits
  CHECK(computed_weights(a, WeightMethod::heat, &cache) == heat);     // kept: the same result, not recomputed
  CHECK(cache.find(a, WeightMethod::heat) == heat);
  CHECK_FALSE(cache.find(a, WeightMethod::geodesic));
  const auto geodesic = computed_weights(a, WeightMethod::geodesic, &cache);
  CHECK(geodesic != heat);
  CHECK(same_weights(geodesic->weights, direct(a, WeightMethod::geodesic)));
  // The model's own weights are no input: the tube with rigid weights has the same computed ones.
  const Model rigid = tube(17, CylinderWeights::rigid);
  CHECK_FALSE(same_weights(rigid.weights, a.weights));
  CHECK(computed_weights(rigid, WeightMethod::heat, &cache) == heat);
  // Another mesh is another entry.
  const Model b = tube(19);
  CHECK_FALSE(cache.find(b, WeightMethod::heat));
  CHECK(computed_weights(b, WeightMethod::heat, &cache) != heat);
  // Without a cache: computed each time.
  CHECK(computed_weights(a, WeightMethod::heat) != computed_weights(a, WeightMethod::heat));
}

TEST_CASE("own_weights_or: the model's own weights, or the method's for a mesh without them", "[weights]") {
  const auto cache = std::make_shared<const WeightsCache>();
  const WeightsFromModel hook = own_weights_or(WeightMethod::heat, cache);
  Model m = tube(21, CylinderWeights::smooth);
  CHECK(same_weights(hook(m), m.weights));
  CHECK_FALSE(cache->find(m, WeightMethod::heat));  // nothing computed for a model with its own
  m.weights = SkinWeights{};                        // as an OBJ without sk lines reads
  CHECK(same_weights(hook(m), direct(m, WeightMethod::heat)));
  CHECK(cache->find(m, WeightMethod::heat));  // kept for the views, which find it there
}

TEST_CASE("the views' weights: at once for a small model, on a worker past the threshold, announced",
          "[weights][viewer]") {
  using Kind = WeightsPrecompute::Event::Kind;
  const Model small = tube(23);
  WeightsPrecompute pre;
  const auto now = pre.ready(small, WeightMethod::heat, "small");
  REQUIRE(now);
  CHECK(same_weights(now->weights, direct(small, WeightMethod::heat)));
  CHECK_FALSE(pre.running());
  auto e = pre.take_event();
  REQUIRE(e);
  CHECK((e->kind == Kind::ready && e->method == WeightMethod::heat && e->label == "small"));
  CHECK_FALSE(pre.take_event());                                // once
  CHECK(pre.ready(small, WeightMethod::heat, "small") == now);  // kept
  CHECK_FALSE(pre.take_event());

  const Model big = tube(25);
  pre.background_vertices = 0;  // this small model on the worker too
  CHECK_FALSE(pre.ready(big, WeightMethod::geodesic, "big"));
  CHECK(pre.running());
  CHECK(pre.running_method() == WeightMethod::geodesic);
  CHECK(pre.running_vertices() == big.mesh.vertex_count());
  e = pre.take_event();
  REQUIRE(e);
  CHECK((e->kind == Kind::computing && e->method == WeightMethod::geodesic && e->label == "big"));
  // Another set asked meanwhile waits for the worker.
  CHECK_FALSE(pre.ready(big, WeightMethod::heat, "big"));
  CHECK_FALSE(pre.take_event());
  std::shared_ptr<const ComputedWeights> done;
  double seconds = 0.0;
  WeightsProgress::State progress;  // the start: surface, 0
  wait_until(
      [&] {
        CHECK(pre.running_seconds() >= seconds);
        seconds = pre.running_seconds();
        const WeightsProgress::State now = pre.running_progress();
        if (pre.running()) {  // as far as it was, or further
          CHECK(now.phase >= progress.phase);
          CHECK(now.fraction >= progress.fraction);
          progress = now;
        }
        pre.poll();
        done = pre.ready(big, WeightMethod::geodesic, "big");
      },
      [&] { return done != nullptr; });
  CHECK(same_weights(done->weights, direct(big, WeightMethod::geodesic)));
  CHECK(pre.cache()->find(big, WeightMethod::geodesic) == done);
  CHECK_FALSE(pre.running());
  CHECK(pre.running_progress().fraction == 0.0f);  // none runs
  // Each quarter passed once, in order, in a phase no earlier than the last; 100% when done.
  WeightsPhase phase = WeightsPhase::surface;
  for (const int percent : {25, 50, 75, 100}) {
    e = pre.take_event();
    REQUIRE(e);
    INFO(percent << "%");
    CHECK((e->kind == Kind::progress && e->method == WeightMethod::geodesic && e->label == "big"));
    CHECK(e->percent == percent);
    CHECK(e->phase >= phase);
    phase = e->phase;
  }
  CHECK(phase == WeightsPhase::done);
  e = pre.take_event();
  REQUIRE(e);
  CHECK((e->kind == Kind::ready && e->method == WeightMethod::geodesic && e->label == "big"));
  CHECK(pre.error(big, WeightMethod::geodesic).empty());
}

TEST_CASE("the split view's halves differ in one setting: the method or the weight set", "[weights][split]") {
  ViewSettings s;
  s.display.method = SkinningMethod::dual_quaternion;
  s.weights = kGeodesic;
  ViewHalves v = view_halves(s);
  CHECK(v.count == 1);
  CHECK((v.halves[0].method == SkinningMethod::dual_quaternion && v.halves[0].weights == kGeodesic));
  s.split = true;  // by method (the default): lbs | dqs, both with the view's weights
  v = view_halves(s);
  CHECK(v.count == 2);
  CHECK((v.halves[0].method == SkinningMethod::linear_blend && v.halves[0].weights == kGeodesic));
  CHECK((v.halves[1].method == SkinningMethod::dual_quaternion && v.halves[1].weights == kGeodesic));
  s.split_differs = SplitSetting::weights;  // own | heat, both by the view's method
  v = view_halves(s);
  CHECK((v.halves[0].method == SkinningMethod::dual_quaternion && v.halves[0].weights == kOwn));
  CHECK((v.halves[1].method == SkinningMethod::dual_quaternion && v.halves[1].weights == kHeat));
  CHECK(methods_on_screen(s).size() == 1);  // one method on screen: one column of measures

  // Each half's label says what it draws in the setting that differs, and what it stands in for.
  char label[48];
  const ViewHalf lbs_own{SkinningMethod::linear_blend, kOwn}, cor_own{SkinningMethod::centres_of_rotation, kOwn},
      lbs_heat{SkinningMethod::linear_blend, kHeat};
  split_half_label(SplitSetting::method, lbs_own, lbs_own, label, sizeof label);
  CHECK(std::string(label) == "linear blend (lbs)");
  split_half_label(SplitSetting::method, lbs_own, cor_own, label, sizeof label);
  CHECK(std::string(label) == "linear blend (lbs), until cor is ready");
  split_half_label(SplitSetting::weights, lbs_heat, lbs_heat, label, sizeof label);
  CHECK(std::string(label) == "heat weights");
  split_half_label(SplitSetting::weights, lbs_own, lbs_heat, label, sizeof label);
  CHECK(std::string(label) == "own weights, until heat is ready");
  split_half_label(SplitSetting::method, lbs_own, cor_own, label, 8);  // cut to fit
  CHECK(std::string(label) == "linear ");

  // Every two weight sets, in kWeightSets' order.
  REQUIRE(weight_set_pairs().size() == 3);
  CHECK(weight_set_pairs()[0].label == "own | heat");
  CHECK(weight_set_pairs()[2].label == "heat | geodesic");
  const WeightSetPair p = parse_split_weights("geodesic,own");
  CHECK((p.left == kGeodesic && p.right == kOwn));
  for (const char* bad : {"own,own", "own", "own,heat,geodesic", "own,rigid", "own,"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_split_weights(bad), UsageError);
  }
}

TEST_CASE("the views draw the chosen weight set: one view, or a weights split's two", "[weights][split][viewer]") {
  test::viewer_context();
  const Model* shown = nullptr;
  ViewSettings view = weight_colours();
  const gpu::Image own = cat_frame(view, {96, 96});
  view.weights = kHeat;
  const gpu::Image heat = cat_frame(view, {96, 96}, &shown);
  {
    // The first view's model carries the set it draws (what the inspector and the measures read).
    ViewerApp app(slots("cat"), view);
    app.select(0, 1.0f);
    app.render({16, 16});
    REQUIRE(app.model());
    CHECK(same_weights(app.model()->weights, direct(*app.slot(0).model, WeightMethod::heat)));
    CHECK(&app.render_model()->model() == app.model());
    CHECK(same_weights(app.slot(0).model->weights, load_model(app.slot(0).request).weights));  // the slot keeps its own
  }
  const int n = gpu::count_differing_pixels(own, heat, 8);
  INFO("own against heat: " << n << " pixels differ");
  CHECK(n > 300);

  // The split: own | heat, each half what the half-wide window draws with it alone.
  view = weight_colours();
  view.split = true;
  view.split_differs = SplitSetting::weights;
  view.split_weights = {kOwn, kHeat};
  const gpu::Image split = cat_frame(view, {192, 96}, &shown);
  const gpu::Image left = columns(split, 0, 96), right = columns(split, 96, 96);
  CHECK(gpu::count_differing_pixels(left, own, 8) <= 8);
  CHECK(gpu::count_differing_pixels(right, heat, 8) <= 8);
  CHECK(gpu::count_differing_pixels(left, right, 8) > 300);

  // The one-joint heat map shows either set too.
  view.display.colouring = gpu::Colouring::heatmap;
  view.display.heat_joint = 0;  // spine_root: of the first joints, the one whose two heat maps differ most
  const gpu::Image joint = cat_frame(view, {192, 96});
  CHECK(gpu::count_differing_pixels(columns(joint, 0, 96), columns(joint, 96, 96), 8) > 100);
  CHECK(gpu::count_differing_pixels(columns(joint, 0, 96), left, 8) > 100);  // not the weight colours
}

TEST_CASE("past the threshold the views draw the own weights until the computed ones are there", "[weights][viewer]") {
  test::viewer_context();
  ModelRequest r;
  r.model = "cylinder";
  r.cylinder.samples_around = 27;  // a tube no other test computes weights for
  ViewSettings view = weight_colours();
  view.weights = kGeodesic;
  ViewerApp app(make_slots({r}, r.cylinder), view);
  app.select(0, 1.0f);
  REQUIRE(app.model());
  app.weights_precompute().background_vertices = 0;
  gpu::Framebuffer fb(32, 32, 1);
  fb.bind();
  app.render({32, 32});
  CHECK(app.weights_precompute().running());
  CHECK(app.drawn_halves().halves[0].weights == kOwn);
  CHECK(app.model() == &*app.slot(0).model);  // the own, meanwhile
  wait_until([&] { app.render({32, 32}); }, [&] { return app.weights_drawable(kGeodesic); });
  CHECK(app.drawn_halves().halves[0].weights == kGeodesic);
  CHECK(same_weights(app.model()->weights, direct(*app.slot(0).model, WeightMethod::geodesic)));
  // Another model: its own copy again (the weights kept in the cache are found there).
  app.rebuild_cylinder(
      [&] {
        CylinderParams p = r.cylinder;
        p.weights = CylinderWeights::rigid;  // the same mesh: the same computed weights
        return p;
      }(),
      1.0f);
  app.render({32, 32});
  CHECK(app.weights_drawable(kGeodesic));
  CHECK(same_weights(app.model()->weights, direct(*app.slot(0).model, WeightMethod::geodesic)));
}
