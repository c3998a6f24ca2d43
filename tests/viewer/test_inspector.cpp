// The inspector's numbers, picking and the lesson's steps, on the viewer's state
// over an OSMesa context (no window). Expected values are worked by hand from
// the cylinder's definition: joints at z = 0, 25, 50; clip bend turns joint 1 by
// 30 k degrees about x at key k.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/analysis/inspection.hpp"
#include "core/io/model_loader.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "app/viewer/lesson.hpp"
#include "app/viewer/picking.hpp"
#include "app/viewer/viewer_app.hpp"
#include "gpu/context.hpp"
#include "tests/viewer/stdout_capture.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

namespace {

// The index of the lesson step called `title` (steps are counted from the table, never by number).
int step_titled(const std::string& title) {
  for (int i = 0; i < lesson_step_count(); ++i)
    if (title == lesson_step(i).title) return i;
  FAIL("no lesson step called " << title);
  return -1;
}

void inspector_context() {
  static std::unique_ptr<gpu::GlContext> c = gpu::create_headless_context(64, 64);
  c->make_current();
}

std::vector<ModelSlot> cylinder_slots(CylinderWeights weights = CylinderWeights::linear) {
  ModelRequest r;
  r.model = "cylinder";
  r.cylinder.weights = weights;
  return make_slots({r}, r.cylinder);
}

// The cylinder paused at `frame` of bend.
void at_frame(ViewerApp& app, double frame) {
  app.select(0, 4.0f / 3.0f);
  REQUIRE(app.model());
  app.player()->seek_frame(frame);
  app.player()->set_playing(false);
  app.update(0.0);
}

void check_vec(const glm::vec3& v, float x, float y, float z, float eps = 1e-4f) {
  CHECK(v.x == Approx(x).margin(eps));
  CHECK(v.y == Approx(y).margin(eps));
  CHECK(v.z == Approx(z).margin(eps));
}

const float kPi = 3.14159265358979f;
const float kS60 = std::sin(kPi / 3.0f), kC60 = std::cos(kPi / 3.0f);

}  // namespace

TEST_CASE("inspector: the cylinder's joints at frame 2 of bend", "[inspector]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});
  at_frame(app, 2.0);
  const Model& m = *app.model();

  const JointReport j1 = inspect_joint(m, app.pose(), 1);
  CHECK(j1.parent == 0);
  CHECK(j1.parent_name == m.skeleton.names[0]);
  check_vec(j1.global.translation, 0.0f, 0.0f, 25.0f);
  CHECK(j1.global.angle_degrees == Approx(60.0f).margin(1e-3));
  check_vec(j1.global.axis, 1.0f, 0.0f, 0.0f);
  // The quaternion of 60 degrees about +x: (sin 30, 0, 0, cos 30), up to sign.
  const float sign = j1.global.rotation.w < 0.0f ? -1.0f : 1.0f;
  CHECK(sign * j1.global.rotation.x == Approx(0.5f).margin(1e-5));
  CHECK(sign * j1.global.rotation.w == Approx(std::cos(kPi / 6.0f)).margin(1e-5));
  // Joint 0 does not move, so the local frame of joint 1 is its global one.
  check_vec(j1.local.translation, 0.0f, 0.0f, 25.0f);
  CHECK(j1.local.angle_degrees == Approx(60.0f).margin(1e-3));
  // Bind: unrotated at z = 25; its inverse moves z = 25 back to the origin.
  check_vec(j1.bind.translation, 0.0f, 0.0f, 25.0f);
  CHECK(j1.bind.angle_degrees == Approx(0.0f).margin(1e-3));
  check_vec(j1.inverse_bind.translation, 0.0f, 0.0f, -25.0f);
  check_vec(glm::vec3(j1.inverse_bind.matrix[3]), 0.0f, 0.0f, -25.0f);
  // S_1 = G_1 B_1^-1 turns 60 degrees about the line x-axis through z = 25, so it
  // keeps (0, 0, 25) and takes (0, 0, 50) to (0, -25 sin 60, 25 + 25 cos 60).
  check_vec(glm::vec3(j1.skinning.matrix * glm::vec4(0, 0, 25, 1)), 0.0f, 0.0f, 25.0f);
  check_vec(glm::vec3(j1.skinning.matrix * glm::vec4(0, 0, 50, 1)), 0.0f, -25.0f * kS60, 25.0f + 25.0f * kC60);
  CHECK(j1.skinning.angle_degrees == Approx(60.0f).margin(1e-3));
  // The dual quaternion does what the matrix does.
  check_vec(transform_point(j1.skinning_dual_quaternion, glm::vec3(0, 0, 50)), 0.0f, -25.0f * kS60,
            25.0f + 25.0f * kC60);
  // Column-major matrix of G_1: rotation columns then translation.
  check_vec(glm::vec3(j1.global.matrix[1]), 0.0f, kC60, kS60);
  check_vec(glm::vec3(j1.global.matrix[3]), 0.0f, 0.0f, 25.0f);

  const JointReport j2 = inspect_joint(m, app.pose(), 2);
  CHECK(j2.parent == 1);
  check_vec(j2.global.translation, 0.0f, -25.0f * kS60, 25.0f + 25.0f * kC60);
  CHECK(j2.global.angle_degrees == Approx(60.0f).margin(1e-3));
  check_vec(j2.local.translation, 0.0f, 0.0f, 25.0f);
  CHECK(j2.local.angle_degrees == Approx(0.0f).margin(1e-3));

  const std::string text = format_joint(j1);
  CHECK(text.find("global G_j") != std::string::npos);
  CHECK(text.find("60.000 deg about (1.0000, 0.0000, 0.0000)") != std::string::npos);
  CHECK(text.find("translation (0.0000, 0.0000, 25.0000)") != std::string::npos);
}

TEST_CASE("inspector: a vertex's influences, blend, and what the GPU drew", "[inspector]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});
  at_frame(app, 2.0);
  const Model& m = *app.model();
  // A vertex on the top ring (z = 50): linear weights give it w_1 = 1, so it
  // turns with joint 1 by 60 degrees about x around z = 25.
  std::size_t top = m.mesh.vertex_count();
  for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v)
    if (m.mesh.positions[v].z == 50.0f && m.mesh.positions[v].y > 1.0f) top = v;
  REQUIRE(top < m.mesh.vertex_count());
  const glm::vec3 p0 = m.mesh.positions[top];
  const VertexReport r = inspect_vertex(m, app.pose(), top);
  check_vec(r.rest, p0.x, p0.y, p0.z);
  const glm::vec3 expected(p0.x, p0.y * kC60 - 25.0f * kS60, 25.0f + p0.y * kS60 + 25.0f * kC60);
  check_vec(r.methods[SkinningMethod::linear_blend].cpu, expected.x, expected.y, expected.z);
  REQUIRE(r.palette_valid);
  REQUIRE(r.methods[SkinningMethod::dual_quaternion].valid);
  check_vec(r.methods[SkinningMethod::dual_quaternion].cpu, expected.x, expected.y, expected.z);
  CHECK_FALSE(r.methods[SkinningMethod::centres_of_rotation].valid);  // no centres given
  float total = 0.0f;
  for (const InfluenceNumbers& n : r.influences) {
    total += n.weight;
    if (n.joint == 1) check_vec(n.transformed, expected.x, expected.y, expected.z);
  }
  CHECK(total == Approx(1.0f));

  // A vertex at the middle of the tube: half of S_0 p0 (= p0) and half of S_1 p0.
  std::size_t mid = m.mesh.vertex_count();
  for (std::size_t v = 0; v < m.mesh.vertex_count(); ++v)
    if (std::abs(m.mesh.positions[v].z - 25.0f) < 0.7f && m.mesh.positions[v].y > 3.9f) mid = v;
  REQUIRE(mid < m.mesh.vertex_count());
  const VertexReport h = inspect_vertex(m, app.pose(), mid);
  glm::vec3 sum(0.0f);
  for (const InfluenceNumbers& n : h.influences) {
    const glm::vec3 q = h.rest;
    const glm::vec3 moved =
        n.joint == 0 ? q : glm::vec3(q.x, q.y * kC60 - (q.z - 25.0f) * kS60, 25.0f + q.y * kS60 + (q.z - 25.0f) * kC60);
    check_vec(n.transformed, moved.x, moved.y, moved.z);
    sum += n.weight * moved;
  }
  check_vec(h.methods[SkinningMethod::linear_blend].cpu, sum.x, sum.y, sum.z);

  // The GPU's read-back (what the inspector shows beside it) agrees within float rounding.
  std::vector<glm::vec3> positions, normals;
  REQUIRE(app.render_model());
  app.renderer().skin_on_gpu(*app.render_model(), app.pose(), positions, normals, SkinningMethod::linear_blend);
  check_vec(positions[top], expected.x, expected.y, expected.z, 1e-3f);
  app.renderer().skin_on_gpu(*app.render_model(), app.pose(), positions, normals, SkinningMethod::dual_quaternion);
  const glm::vec3 dqs = h.methods[SkinningMethod::dual_quaternion].cpu;
  check_vec(positions[mid], dqs.x, dqs.y, dqs.z, 1e-3f);
}

TEST_CASE("picking: projection, the nearest joint within a few pixels, the front triangle's vertex", "[inspector]") {
  // Looking from +z at the origin (yaw 0, pitch 0) from distance 10.
  gpu::OrbitCamera c;
  c.target = glm::vec3(0.0f);
  c.distance = 10.0f;
  c.yaw_degrees = 0.0f;
  c.pitch_degrees = 0.0f;
  const glm::vec2 viewport(800.0f, 600.0f);
  const glm::mat4 vp = gpu::projection_matrix(c, viewport.x / viewport.y) * gpu::view_matrix(c);
  glm::vec2 s;
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f), viewport, s));
  CHECK(s.x == Approx(400.0f));
  CHECK(s.y == Approx(300.0f));
  // A point at the top of the field of view, 10 tan(fov / 2) above the target.
  const float top = 10.0f * std::tan(0.5f * c.fov_y_degrees * kPi / 180.0f);
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f, top, 0.0f), viewport, s));
  CHECK(s.y == Approx(0.0f).margin(1e-2));
  CHECK_FALSE(project_to_screen(vp, glm::vec3(0.0f, 0.0f, 20.0f), viewport, s));  // behind the eye

  const std::vector<RigidFrame> joints = {{glm::quat(1, 0, 0, 0), glm::vec3(0.0f)},
                                          {glm::quat(1, 0, 0, 0), glm::vec3(0.0f, top / 2.0f, 0.0f)}};
  CHECK(pick_joint(joints, vp, viewport, glm::vec2(400.0f, 150.0f)) == 1);  // top / 2: a quarter down
  CHECK(pick_joint(joints, vp, viewport, glm::vec2(405.0f, 303.0f)) == 0);
  CHECK(pick_joint(joints, vp, viewport, glm::vec2(400.0f, 200.0f)) == -1);  // 50 pixels from both

  // Two triangles under the centre, one at z = 1 (nearer the eye) in front of one at z = -1.
  const std::vector<glm::vec3> positions = {{-1, -1, -1}, {1, -1, -1}, {0, 1, -1},
                                            {-1, -1, 1},  {1, -1, 1},  {0, 1.2f, 1}};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 3, 4, 5};
  CHECK(pick_vertex(positions, indices, vp, viewport, glm::vec2(400.0f, 300.0f)) ==
        5);  // the front one; its apex is nearest
  CHECK(pick_vertex(positions, std::span(indices).first(3), vp, viewport, glm::vec2(400.0f, 300.0f)) == 2);
  CHECK(pick_vertex(positions, indices, vp, viewport, glm::vec2(10.0f, 10.0f)) == -1);
}

TEST_CASE("picking in the viewer: joint 1 of the bent cylinder, a surface vertex, nothing, the heat map's joint",
          "[inspector]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});
  at_frame(app, 2.0);
  app.settings().display.skeleton = true;
  const glm::vec2 viewport(800.0f, 600.0f);
  const glm::mat4 vp = gpu::projection_matrix(app.camera(), viewport.x / viewport.y) * gpu::view_matrix(app.camera());
  glm::vec2 j1;
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f, 0.0f, 25.0f), viewport, j1));  // joint 1, by hand
  Selection s = pick(app, j1 + glm::vec2(3.0f, -2.0f), viewport);
  CHECK(s.kind == Selection::Kind::joint);
  CHECK(s.index == 1);
  CHECK(app.selection().index == 1);
  // Without the skeleton drawn, the same click lands on the surface.
  app.settings().display.skeleton = false;
  s = pick(app, j1, viewport);
  REQUIRE(s.kind == Selection::Kind::vertex);
  // The vertex picked lies on the deformed surface near the joint (the tube's radius is 4).
  std::vector<glm::vec3> positions, normals;
  skin_linear_blend(*app.model(), app.pose(), positions, normals);
  CHECK(glm::length(positions[static_cast<std::size_t>(s.index)] - glm::vec3(0, 0, 25)) < 4.0f + 1.5f);
  s = pick(app, glm::vec2(2.0f, 2.0f), viewport);  // the corner: background
  CHECK(s.kind == Selection::Kind::none);

  // A joint picked while one joint's weights show becomes the heat map's joint; under
  // the other colourings, or a vertex or nothing picked, it stays.
  app.settings().display.skeleton = true;
  glm::vec2 j0;
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f), viewport, j0));  // joint 0, the root
  app.settings().display.heat_joint = 0;
  app.settings().display.colouring = gpu::Colouring::weights;
  REQUIRE(pick(app, j1, viewport).index == 1);
  CHECK(app.settings().display.heat_joint == 0);
  app.settings().display.colouring = gpu::Colouring::heatmap;
  REQUIRE(pick(app, j1, viewport).index == 1);
  CHECK(app.settings().display.heat_joint == 1);
  REQUIRE(pick(app, j0, viewport).index == 0);
  CHECK(app.settings().display.heat_joint == 0);
  app.settings().display.skeleton = false;
  app.settings().display.heat_joint = 1;
  REQUIRE(pick(app, j1, viewport).kind == Selection::Kind::vertex);
  REQUIRE(pick(app, glm::vec2(2.0f, 2.0f), viewport).kind == Selection::Kind::none);
  CHECK(app.settings().display.heat_joint == 1);
}

TEST_CASE("lesson: every step sets up its model and toggles", "[inspector]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});  // no cat on the command line
  app.select(0, 1.0f);
  // Counted from the table (lesson.cpp), not a literal; the CoR step found by what it shows.
  const int steps = lesson_step_count();
  REQUIRE(steps >= 17);
  int cor_step = -1;
  for (int i = 0; i < steps; ++i) {
    INFO("step " << i + 1 << ": " << lesson_step(i).title);
    apply_lesson_step(app, i, 1.0f);
    if (app.settings().split && app.settings().split_left == SkinningMethod::dual_quaternion &&
        app.settings().split_right == SkinningMethod::centres_of_rotation)
      cor_step = i;
    CHECK(app.lesson_step() == i);
    REQUIRE(app.model());
    const bool cat_step = (i >= step_titled("The cat at rest") && i <= step_titled("GPU against CPU")) ||
                          i == lesson_step_named("heat-weights");
    CHECK(app.slot(app.current()).is_cylinder() == !cat_step);
    CHECK(std::string(lesson_step(i).formula).size() > 0);
    app.update(0.1);
    app.render({64, 64});
  }
  // The project's cat was added once, for the cat steps.
  REQUIRE(app.slot_count() == 2);
  CHECK(app.slot(1).label == "cat");
  // Step 5: rigid weights; step 7 linear; LBS against DQS: the split view at 180 degrees of twist.
  REQUIRE(cor_step >= 1);
  apply_lesson_step(app, step_titled("Rigid weights"), 1.0f);
  CHECK(app.model()->weights.weights[0] == 1.0f);
  CHECK(app.cylinder_params().weights == CylinderWeights::rigid);
  CHECK(app.settings().display.colouring == gpu::Colouring::weights);
  apply_lesson_step(app, step_titled("Local and global frames"), 1.0f);  // local vs global: frame 2, skeleton and axes
  CHECK(app.player()->frame() == Approx(2.0));
  CHECK(app.settings().display.joint_axes);
  CHECK(app.cylinder_params().weights == CylinderWeights::linear);
  apply_lesson_step(app, step_titled("LBS against DQS"), 1.0f);
  CHECK(app.model()->clips[static_cast<std::size_t>(app.player()->clip())].name == "twist");
  CHECK(app.settings().split);
  // The twist turns joint 1 by 60 degrees a key: 180 at frame 3, where LBS pinches most.
  CHECK(app.player()->frame() == Approx(3.0));
  CHECK(glm::degrees(glm::angle(app.pose().local[1].rotation)) == Approx(180.0f).margin(0.01));
  const float whole_tube_distance = app.camera().distance;  // LBS | DQS frames the whole tube
  apply_lesson_step(app, cor_step, 1.0f);                   // DQS | CoR on the bend
  // A close-up of the elbow from the side (+x, across the bend about x): the cube of
  // 1.6 radii about joint 1 framed, where the DQS bulge shows in the outline.
  CHECK(app.camera().yaw_degrees == Approx(90.0f));
  CHECK(app.camera().pitch_degrees == Approx(0.0f).margin(1e-4));
  CHECK(app.camera().distance < 0.6f * whole_tube_distance);
  CHECK(glm::length(app.camera().target - app.pose().global[1].translation) < 2.0f * app.cylinder_params().radius);
  CHECK(app.model()->clips[static_cast<std::size_t>(app.player()->clip())].name == "bend");
  CHECK(app.player()->frame() == Approx(3.0));
  CHECK(std::string(lesson_step(cor_step).formula).find("p*") != std::string::npos);
  int count = 0;
  const auto views = app.views({200, 100}, count);
  CHECK(count == 2);
  CHECK(views[0].display.method == SkinningMethod::dual_quaternion);
  CHECK(views[1].display.method == SkinningMethod::centres_of_rotation);
  apply_lesson_step(app, step_titled("Interpolating between keys"), 1.0f);
  CHECK(!app.settings().split);  // the next step that is not the split one turns it off
  // PageUp / PageDown move by one and stop at the ends.
  const int last = lesson_step_count() - 1;
  apply_lesson_step(app, last, 1.0f);
  move_lesson(app, +1, 1.0f);
  CHECK(app.lesson_step() == last);
  move_lesson(app, -1, 1.0f);
  CHECK(app.lesson_step() == last - 1);
  apply_lesson_step(app, step_titled("The blink"), 1.0f);  // the cat's lids held shut
  CHECK(app.animation().held_blink == 1.0f);
}

TEST_CASE("lesson: a step that needs eyelids on a model without them says so and takes the project's cat",
          "[inspector][assimp]") {
  inspector_context();
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  ModelRequest imported;
  imported.model = std::string(env && *env ? env : "/usr/share/assimp/models") + "/FBX/huesitos.fbx";
  ViewerApp app(make_slots({imported}, {}), ViewSettings{});
  app.select(0, 1.0f);
  REQUIRE(app.model());
  REQUIRE(!app.can_blink());
  apply_lesson_step(app, step_titled("The cat's skeleton"), 1.0f);
  CHECK(app.current() == 0);  // the imported model is the lesson's cat where eyelids are not needed
  CHECK(app.lesson_note().empty());
  apply_lesson_step(app, step_titled("The blink"), 1.0f);
  CHECK(app.slot(app.current()).request.model == "cat");
  CHECK(app.can_blink());
  CHECK(app.animation().held_blink == 1.0f);
  CHECK(app.lesson_note().find("cannot blink") != std::string::npos);
  CHECK(app.lesson_note().find("project's cat") != std::string::npos);
}

TEST_CASE("lesson: a cat given on the command line is the lesson's cat", "[inspector]") {
  inspector_context();
  ModelRequest cat, cyl;
  cat.model = "cat";
  cyl.model = "cylinder";
  ViewerApp app(make_slots({cat, cyl}, {}), ViewSettings{});
  app.select(0, 1.0f);
  apply_lesson_step(app, step_titled("The cat at rest"), 1.0f);
  CHECK(app.current() == 0);
  CHECK(app.slot_count() == 2);  // nothing added
  CHECK(app.settings().bind_pose);
}

TEST_CASE("split view beside the panel: the halves share the part the panel leaves, and a click reads its half",
          "[inspector][split]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});
  at_frame(app, 2.0);
  app.set_panel_cover(0.3f);  // the left 30% of the width
  app.set_split(true, 2.0f);  // a 1000 x 500 window: framed for a half of its uncovered part
  app.settings().display.skeleton = true;
  int count = 0;
  auto views = app.views({1000, 500}, count);
  REQUIRE(count == 2);
  CHECK(views[0].origin.x == 300);  // right of the panel
  CHECK(views[0].size.x == 350);
  CHECK(views[1].origin.x == 650);
  CHECK(views[1].size.x == 350);
  CHECK(views[0].display.method == SkinningMethod::linear_blend);
  CHECK(views[1].display.method == SkinningMethod::dual_quaternion);
  CHECK(app.view_aspect(2.0f) == Approx(0.5f * 2.0f * 0.7f));
  // A click on joint 1 as the DQS half draws it: the half's own pixels, offset by its origin.
  const glm::vec2 half(350.0f, 500.0f);
  const glm::mat4 vp = gpu::projection_matrix(app.camera(), half.x / half.y) * gpu::view_matrix(app.camera());
  glm::vec2 j1;
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f, 0.0f, 25.0f), half, j1));
  Selection s = pick(app, j1 + glm::vec2(650.0f, 0.0f), glm::vec2(1000.0f, 500.0f));
  CHECK(s.kind == Selection::Kind::joint);
  CHECK(s.index == 1);
  // And in the LBS half.
  s = pick(app, j1 + glm::vec2(300.0f, 0.0f), glm::vec2(1000.0f, 500.0f));
  CHECK(s.kind == Selection::Kind::joint);
  CHECK(s.index == 1);
  // The surface at the root, as each half draws it: a vertex, picked by that half's method.
  app.settings().display.skeleton = false;
  glm::vec2 root;
  REQUIRE(project_to_screen(vp, glm::vec3(0.0f, 0.0f, 2.0f), half, root));  // on the axis, just inside the tube
  INFO("the root in a half at " << root.x << ", " << root.y);
  REQUIRE(root.x > 0.0f);
  REQUIRE(root.x < half.x);
  s = pick(app, root + glm::vec2(300.0f, 0.0f), glm::vec2(1000.0f, 500.0f));
  CHECK(s.kind == Selection::Kind::vertex);
  CHECK(s.view_method == SkinningMethod::linear_blend);
  s = pick(app, root + glm::vec2(650.0f, 0.0f), glm::vec2(1000.0f, 500.0f));
  CHECK(s.kind == Selection::Kind::vertex);
  CHECK(s.view_method == SkinningMethod::dual_quaternion);
  // With the panel hidden the halves take the whole width; without the split, one view.
  app.settings().show_panel = false;
  views = app.views({1000, 500}, count);
  CHECK(views[0].origin.x == 0);
  CHECK(views[0].size.x == 500);
  CHECK(views[1].origin.x == 500);
  app.settings().split = false;
  views = app.views({1000, 500}, count);
  CHECK(count == 1);
  CHECK(views[0].size.x == 1000);
}

namespace {

// `skinlab-cli ARGS`'s standard output.
std::string cli_output(const std::string& args) {
  const std::string command = std::string(SKINLAB_CLI) + " " + args;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  return out;
}

// The numbers of the JSON array after `"key":[` at or after `from` (the CLI's
// output: no spaces, numbers only inside these arrays).
std::vector<float> json_numbers(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::size_t at = json.find("\"" + key + "\":[", from);
  REQUIRE(at != std::string::npos);
  std::vector<float> numbers;
  const char* p = json.c_str() + at + key.size() + 4;
  while (*p != ']') {
    char* end = nullptr;
    numbers.push_back(std::strtof(p, &end));
    REQUIRE(end != p);
    p = *end == ',' ? end + 1 : end;
  }
  return numbers;
}

float json_number(const std::string& json, const std::string& key, std::size_t from) {
  const std::size_t at = json.find("\"" + key + "\":", from);
  REQUIRE(at != std::string::npos);
  return std::strtof(json.c_str() + at + key.size() + 3, nullptr);
}

// The frame `key` of the CLI's joint report, as FrameNumbers.
FrameNumbers cli_frame(const std::string& json, const std::string& key) {
  const std::size_t from = json.find("\"" + key + "\":{");
  REQUIRE(from != std::string::npos);
  FrameNumbers f;
  const std::vector<float> q = json_numbers(json, "rotation", from), t = json_numbers(json, "translation", from),
                           axis = json_numbers(json, "axis", from), m = json_numbers(json, "matrix", from);
  REQUIRE((q.size() == 4 && t.size() == 3 && axis.size() == 3 && m.size() == 16));
  f.rotation = glm::quat(q[3], q[0], q[1], q[2]);
  f.translation = {t[0], t[1], t[2]};
  f.axis = {axis[0], axis[1], axis[2]};
  f.angle_degrees = json_number(json, "angle_degrees", from);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f.matrix[c][r] = m[static_cast<std::size_t>(4 * c + r)];
  return f;
}

}  // namespace

TEST_CASE("inspector: the report's text shows skinlab-cli inspect's numbers, huesitos.fbx at frame 5",
          "[inspector][assimp]") {
  const char* env = std::getenv("SKINLAB_ASSIMP_MODELS");
  const std::string path = std::string(env && *env ? env : "/usr/share/assimp/models") + "/FBX/huesitos.fbx";
  ModelRequest request;
  request.model = path;
  const Model model = load_model(request);
  Pose pose;
  evaluate_pose(model, 0, 5.0, ClipEnd::clamp, pose);  // what --frame 5 evaluates
  for (int j = 0; j < model.joint_count(); ++j) {
    INFO("joint " << j);
    const std::string json = cli_output("inspect " + path + " --frame 5 --joint " + std::to_string(j) + " --json");
    const std::string text = format_joint(inspect_joint(model, pose, j));
    // The CLI's numbers, printed as the inspector prints them, are the inspector's text.
    const std::pair<const char*, const char*> frames[] = {{"local", "local L_j (in the parent's frame)"},
                                                          {"global", "global G_j = G_parent L_j"},
                                                          {"bind", "bind B_j"},
                                                          {"inverse_bind", "inverse bind B_j^-1"},
                                                          {"skinning", "skinning S_j = G_j B_j^-1"}};
    for (const auto& [key, title] : frames) {
      const std::string block = format_frame(title, cli_frame(json, key));
      INFO(key << ":\n" << block << "in\n" << text);
      CHECK(text.find(block) != std::string::npos);
    }
    JointReport from_cli;
    const std::size_t dq = json.find("\"dual_quaternion\":{");
    REQUIRE(dq != std::string::npos);
    const std::vector<float> real = json_numbers(json, "real", dq), dual = json_numbers(json, "dual", dq);
    REQUIRE((real.size() == 4 && dual.size() == 4));
    from_cli.skinning_dual_quaternion = {glm::quat(real[3], real[0], real[1], real[2]),
                                         glm::quat(dual[3], dual[0], dual[1], dual[2])};
    const std::string dq_line = format_joint(from_cli).substr(format_joint(from_cli).find("  dual quaternion real"));
    const std::string dq_text = dq_line.substr(0, dq_line.find('\n') + 1);
    CHECK(text.find(dq_text) != std::string::npos);
  }
}

TEST_CASE("lesson: leaving keeps the step, and PageDown or PageUp returns to it, not to step 1", "[inspector]") {
  inspector_context();
  ViewerApp app(cylinder_slots(), ViewSettings{});
  app.select(0, 1.0f);
  CHECK(app.lesson_left_at() == -1);
  move_lesson(app, +1, 1.0f);  // never left: PageDown starts at the first step
  CHECK(app.lesson_step() == 0);
  const int frames_step = step_titled("Local and global frames");
  REQUIRE(frames_step > 0);
  apply_lesson_step(app, frames_step, 1.0f);
  {
    test::StdoutCapture out;
    leave_lesson(app);
    leave_lesson(app);  // outside the lesson: nothing, the step kept
    CHECK(out.text() == "skinlab: left the lesson\n");
  }
  CHECK(app.lesson_step() == -1);
  CHECK(app.lesson_left_at() == frames_step);
  move_lesson(app, +1, 1.0f);
  CHECK(app.lesson_step() == frames_step);  // the step left, not the one after it
  app.leave_lesson();
  move_lesson(app, -1, 1.0f);
  CHECK(app.lesson_step() == frames_step);  // nor the one before
  move_lesson(app, +1, 1.0f);
  CHECK(app.lesson_step() == frames_step + 1);  // inside the lesson PageDown moves on
}
