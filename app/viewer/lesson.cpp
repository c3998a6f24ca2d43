#include "app/viewer/lesson.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/common/usage_error.hpp"
#include "app/viewer/script_output.hpp"
#include "core/error.hpp"

namespace skinlab::viewer {

namespace {

enum class Subject { cylinder, cat };

// What a step shows; everything not named is off.
struct StepSetup {
  Subject subject = Subject::cylinder;
  CylinderWeights weights = CylinderWeights::linear;
  const char* clip = nullptr;  // null: the model's first clip
  bool bind = false;
  double frame = 0.0;
  bool playing = false;
  // What is drawn, and how: the renderer's defaults (the mesh, shaded and
  // textured, skinned on the GPU by linear blend) over the ground.
  gpu::DisplayOptions show{.ground = true};
  float blink = 0.0f;
  bool needs_eyelids = false;  // taught on the project's cat when the chosen cat has none
  // The split view, what its halves differ in and their two methods or weight sets
  // (off: one view by show.method, with the model's own weights).
  bool split = false;
  SplitSetting split_differs = SplitSetting::method;
  SkinningMethod split_left = SkinningMethod::linear_blend, split_right = SkinningMethod::dual_quaternion;
  std::array<WeightSet, 2> split_weights{WeightSet{}, WeightSet{WeightMethod::heat}};
  // A close-up of one joint instead of the whole model (-1): the cube of this many
  // tube radii about it framed, from `direction`.
  int close_up_joint = -1;
  float close_up_radii = 0.0f;
  gpu::ViewDirection direction;
};

struct Step {
  LessonStep text;
  StepSetup setup;
};

StepSetup with(auto f) {
  StepSetup s;
  f(s);
  return s;
}

const std::vector<Step>& steps() {
  using C = gpu::Colouring;
  static const std::vector<Step> s = {
      {{"cylinder-mesh", "The cylinder's mesh", "Q3-Q6",
        "A tube along z, built ring by ring: m = 40 rings of n = 40 vertices around (41 stored per ring: the first is "
        "repeated at the seam for the texture), 1640 vertices, two triangles per quad. The rings along the axis "
        "are what will let the tube bend later; a tube with only its two end rings could not. Vertex k of ring i, "
        "with radius r and length L:",
        "p(i, k) = (r cos(2 pi k / n),  r sin(2 pi k / n),  L i / (m - 1)),   r = 4,   L = 50"},
       with([](StepSetup& s) { s.bind = true; s.show.wireframe = true; })},
      {{"bind-skeleton", "The bind skeleton", "Q7-Q8, Q11-Q12",
        "Three joints on the axis, at z = 0, 25 and 50, none rotated. Each joint's frame is stored relative to its "
        "parent: joint 1 sits 25 along z from joint 0, joint 2 another 25 from joint 1. Bones join each joint to "
        "its parent. L_j: joint j's local frame, a rotation q (a unit quaternion, 1 for none) and a translation t.",
        "L_1 = (q = 1, t = (0, 0, 25)),  L_2 = (q = 1, t = (0, 0, 25))"},
       with([](StepSetup& s) { s.bind = true; s.show.mesh = false; s.show.wireframe = true; s.show.skeleton = true; s.show.joint_axes = true; })},
      {{"local-global", "Local and global frames", "Q9-Q10",
        "A local frame says where a joint is seen from its parent; the global frame says where it is in the world. "
        "Walking from the root down, each global frame G_j is the global frame of its parent p(j) composed with the "
        "local one; q* is the conjugate of q. "
        "Click joint 1 or 2 to read L_j and G_j side by side: at key 2 joint 1 turns 60 degrees, and joint 2, "
        "unrotated locally, is carried along.",
        "G_j = G_p(j) L_j:   q_j = q_p q_l,   t_j = t_p + q_p t_l q_p*   (q_l, t_l: L_j's)"},
       with([](StepSetup& s) { s.frame = 2.0; s.show.mesh = false; s.show.skeleton = true; s.show.joint_axes = true; s.show.bind_ghost = true; })},
      {{"animated-skeleton", "The animated skeleton", "Q13-Q15",
        "The bend clip: four key poses k = 0 to 3, joint 1 turned by 0, 30, 60 and 90 degrees about x. The arrow "
        "keys step from key to key, Space plays them in a loop.",
        "L_1(k) = (rotation of 30 k degrees about x, (0, 0, 25)),  k = 0, 1, 2, 3"},
       with([](StepSetup& s) { s.frame = 1.0; s.show.mesh = false; s.show.skeleton = true; s.show.joint_axes = true; })},
      {{"rigid-weights", "Rigid weights", "Q16",
        "Each vertex p follows one joint: its weight w_j(p) is 1 for joint 0 below z = 25, 1 for joint 1 above. "
        "The colours show which joint owns each vertex.",
        "w_0(p) = 1 if z < L/2, else 0;   w_1 = 1 - w_0"},
       with([](StepSetup& s) { s.weights = CylinderWeights::rigid; s.bind = true; s.show.colouring = C::weights; s.show.skeleton = true; })},
      {{"skinning", "Skinning", "Q17-Q19",
        "To move a vertex with its joint, first undo the joint's bind frame (bring the vertex into the joint's own "
        "frame), then apply the joint's current frame. B_j is joint j's bind (rest) global frame, G_j its current "
        "one, p0 the vertex at rest. With rigid weights the two halves turn apart and the tube tears open at the "
        "joint. Click a vertex to see S_j p0.",
        "S_j = G_j B_j^-1,   p = S_j p0"},
       with([](StepSetup& s) { s.weights = CylinderWeights::rigid; s.frame = 2.0; s.show.skeleton = true; s.show.bind_ghost = true; })},
      {{"linear-weights", "Linear weights", "Q20",
        "Let joint 0's weight fall from 1 to 0 along the tube while joint 1's rises from 0 to 1: each vertex moves "
        "to the weighted average of where its joints would take it, and the tube bends smoothly.",
        "p = sum_j w_j S_j p0,   w_1 = z / L,  w_0 = 1 - w_1"},
       with([](StepSetup& s) { s.frame = 2.0; s.show.colouring = C::weights; s.show.skeleton = true; })},
      {{"heat-weights", "Weights without painting", "after Q20",
        "The cylinder's weights follow a rule; a cat's come with its files (left: the course's cat's were painted "
        "by an artist). Bone heat (Baran and Popovic 2007) computes them from the mesh and the skeleton alone "
        "(right). Each joint owns the bones from it to its children. Its weights w_j are the temperature of the "
        "surface when its bones are hot and the others cold: heat spreads over the surface (the Laplacian Delta) "
        "and enters each vertex i from the nearest bone it sees, at distance d_i, the more the nearer; p_j(i) "
        "says whether that bone is j's. Each vertex then keeps at most six weights, summing to 1. The panel's "
        "\"weights\" computes them for any model.",
        "(-Delta + H) w_j = H p_j,   H_ii = c / d_i^2   (c = 4),   "
        "p_j(i) = 1 if the bone nearest i that i sees is j's, else 0"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.bind = true;  // the weights themselves, unbent
         s.show.colouring = C::weights;
         s.show.skeleton = true;
         s.split = true;
         s.split_differs = SplitSetting::weights;
         s.split_weights = {WeightSet{}, WeightSet{WeightMethod::heat}};
       })},
      {{"interpolation", "Interpolating between keys", "Q21-Q23",
        "Between keys k and k+1 the pose is interpolated at the fraction a of the way: translations linearly, "
        "rotations by slerp along the shorter arc, so the animation runs continuously instead of jumping from key "
        "to key.",
        "t = (1 - a) t_k + a t_k+1,   q = slerp(q_k, q_k+1, a),   a = frame - k"},
       with([](StepSetup& s) { s.frame = 1.5; s.playing = true; s.show.skeleton = true; })},
      {{"cat-rest", "The cat at rest", "Q24",
        "The cat's mesh as modelled, undeformed: the rest (bind) geometry that every pose starts from.",
        "p = p0   (S_j = identity in the bind pose)"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.bind = true; })},
      {{"cat-skeleton", "The cat's skeleton", "Q24",
        "The bind skeleton inside the rest mesh: each joint's bind frame B_j, read from the .skeleton file. Click "
        "a joint to see its frames.",
        "B_j = G_j in the bind pose"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.bind = true; s.show.mesh = false; s.show.wireframe = true; s.show.skeleton = true; })},
      {{"cat-animation", "The cat's animation", "Q24",
        "The skeleton alone, played from the clip's local frames: every joint's global frame is rebuilt from the "
        "root each frame.",
        "G_j(t) = G_p(j)(t) L_j(t)"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.playing = true; s.show.mesh = false; s.show.skeleton = true; s.show.bind_ghost = true; })},
      {{"cat-surface", "The cat's deformed surface", "Q24",
        "Now the surface follows the skeleton: each vertex blends the skinning frames of up to six joints, each "
        "with its weight w_j (the weights of a vertex add up to 1).",
        "p = sum_j w_j G_j B_j^-1 p0"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.playing = true; })},
      {{"cat-weights", "The cat's weights", "Q25",
        "Each joint j has its colour colour_j; a vertex shows its joints' colours mixed by its weights w_j. Pick one "
        "joint in the panel's list to see its weight alone as a heat map.",
        "colour(p) = sum_j w_j colour_j"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.frame = 8.0; s.show.colouring = C::weights; s.show.skeleton = true; })},
      {{"blink", "The blink", "Q27",
        "The eyelids turn shut on top of whatever the cat plays: an additive layer on the eyelid joints, added to "
        "the clip's local frames before the global ones are built: the lid's frame from the clip, L_clip, is "
        "composed with the blink's turn D_blink scaled by a. B blinks; the panel's slider holds them shut.",
        "L_lid = L_clip D_blink(a),   a from 0 (open) to 1 (shut)"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.blink = 1.0f; s.needs_eyelids = true; })},
      {{"gpu-cpu", "GPU against CPU", "Q28",
        "On the GPU the vertex shader does the blend: the J skinning matrices go up as a uniform array S, the "
        "joints j_i and weights w_i ride with each vertex. The CPU path computes the same sum and uploads the vertices. Click a "
        "vertex: the inspector reads back what the GPU drew and shows its difference from the CPU's.",
        "uniform mat4 S[J];   p = sum_i w_i S[j_i] p0   (per vertex, in the shader)"},
       with([](StepSetup& s) { s.subject = Subject::cat; s.frame = 8.0; s.show.skeleton = true; })},
      {{"lbs-dqs", "LBS against DQS", "beyond the sheet",
        "Averaging matrices is not a rotation: where joints twist apart, the linear blend pinches the surface into "
        "a candy wrapper (left: the twist clip at 180 degrees). Dual quaternion skinning (right) blends the frames "
        "as unit dual quaternions D_j and stays rigid, so the tube keeps its thickness. s_j = +1 or -1 puts every "
        "D_j on the same side as the first (their real parts' dot product >= 0), so the blend takes the short way.",
        "LBS: p = (sum w_j S_j) p0     DQS: p = normalize(sum s_j w_j D_j) p0"},
       with([](StepSetup& s) { s.clip = "twist"; s.frame = 3.0; s.split = true; s.show.skeleton = true; })},
      {{"dqs-cor", "DQS against CoR", "beyond the sheet",
        "Dual quaternions turn a vertex rigidly about the joint, so at a bend the outer side keeps its rest "
        "distance from the joint and bulges out of the elbow. Optimized centres of rotation (Le and Hodgins 2016) "
        "give each vertex a centre p*, computed once from the rest mesh: the mean of the rest triangles' centres "
        "v_t, each counted by its area a_t and by s(w, w_t), how much its weights w_t resemble the vertex's w. The "
        "vertex turns about p* by the blended quaternion q while p* moves by the linear blend: "
        "no candy wrapper, no bulge. Left DQS, right CoR, the bend at 90 degrees, the elbow close up from the side: "
        "the knob on the outer corner is the DQS bulge.",
        "CoR: p = R(q) (p0 - p*) + sum w_j S_j p*,   q = normalize(sum s_j w_j q_j),   "
        "p* = sum_t s(w, w_t) a_t v_t / sum_t s(w, w_t) a_t"},
       with([](StepSetup& s) {
         s.weights = CylinderWeights::smooth;
         s.clip = "bend";
         s.frame = 3.0;
         s.split = true;
         s.split_left = SkinningMethod::dual_quaternion;
         s.split_right = SkinningMethod::centres_of_rotation;
         s.show.skeleton = true;
         // The elbow from the side, across the bend (about x): the outer outline is where DQS bulges.
         s.close_up_joint = 1;
         s.close_up_radii = 1.6f;
         s.direction = {90.0f, 0.0f};
       })},
  };
  return s;
}

bool same(const CylinderParams& a, const CylinderParams& b) {
  return a.radius == b.radius && a.length == b.length && a.samples_around == b.samples_around &&
         a.samples_along == b.samples_along && a.weights == b.weights && a.band == b.band;
}

// The slot of the step's subject; adds the project's cat when no cat is listed.
int subject_slot(ViewerApp& app, Subject subject) {
  const bool cylinder = subject == Subject::cylinder;
  for (int i = 0; i < app.slot_count(); ++i) {
    if (app.slot(i).is_cylinder() != cylinder) continue;
    if (!cylinder) app.load_slot(i);  // a model that is listed but not shown yet
    if (cylinder || app.slot(i).model) return i;
  }
  ModelSlot slot;
  slot.label = cylinder ? "cylinder" : "cat";
  slot.request.model = slot.label;
  slot.request.cylinder = app.cylinder_params();
  load(slot);
  if (!cylinder && !slot.model) throw Error("lesson: the project's cat cannot be loaded: " + slot.error);
  return app.add_slot(std::move(slot));
}

}  // namespace

int lesson_step_count() { return static_cast<int>(steps().size()); }

const LessonStep& lesson_step(int index) { return steps()[static_cast<std::size_t>(index)].text; }

int lesson_step_named(std::string_view name) {
  for (int i = 0; i < lesson_step_count(); ++i)
    if (name == lesson_step(i).name) return i;
  return -1;
}

namespace {

std::string lesson_step_names() {
  std::string names;
  for (int i = 0; i < lesson_step_count(); ++i) names += (i ? ", " : "") + std::string(lesson_step(i).name);
  return names;
}

}  // namespace

int parse_lesson_step(const std::string& text) {
  if (const int named = lesson_step_named(text); named >= 0) return named;
  int number = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) {
    if (number >= 1 && number <= lesson_step_count()) return number - 1;
    throw UsageError("--lesson " + text + ": the lesson has steps 1 to " + std::to_string(lesson_step_count()));
  }
  throw UsageError("--lesson expects a step's number (1 to " + std::to_string(lesson_step_count()) +
                   ") or name (" + lesson_step_names() + "), not '" + text + "'");
}

namespace {

// The project's own cat, for a step that needs what the chosen model lacks.
int project_cat_slot(ViewerApp& app) {
  for (int i = 0; i < app.slot_count(); ++i)
    if (app.slot(i).request.model == "cat" && app.slot(i).model) return i;
  ModelSlot slot;
  slot.label = "cat";
  slot.request.model = "cat";
  load(slot);
  if (!slot.model) throw Error("lesson: the project's cat cannot be loaded: " + slot.error);
  return app.add_slot(std::move(slot));
}

// Makes the step's model current; returns the step's note: what it had to change
// (the project's cat, because the chosen model lacks eyelids), or empty.
std::string select_subject(ViewerApp& app, const StepSetup& s, int index, float aspect) {
  const int slot = subject_slot(app, s.subject);
  if (s.subject == Subject::cylinder) {
    CylinderParams wanted;
    wanted.weights = s.weights;
    if (!same(app.cylinder_params(), wanted) || !app.slot(slot).model)
      app.rebuild_cylinder(wanted, aspect);  // reloads the slot, and re-uploads it when current
  }
  if (app.current() != slot || !app.model()) app.select(slot, aspect);
  if (!app.model()) throw Error("lesson step " + std::to_string(index + 1) + ": " + app.slot(slot).error);
  if (!s.needs_eyelids || app.can_blink()) return "";
  const std::string lacking = app.slot(slot).label + " cannot blink (" + app.blink_unavailable() + ")";
  const int cat = project_cat_slot(app);
  if (app.current() != cat) app.select(cat, aspect);
  return lacking + ": this step shows the project's cat.";
}

}  // namespace

// The camera framing the cube of half-side `reach` about `centre` in the part of
// the view the panels leave free, from `direction`.
void close_up(ViewerApp& app, const glm::vec3& centre, float reach, const gpu::ViewDirection& direction,
              float aspect) {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(centre + reach * glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
  const float fov = app.camera().fov_y_degrees;
  app.camera() = gpu::frame_points(corners, app.view_aspect(aspect), app.framing_region(), direction);
  app.camera().fov_y_degrees = fov;
}

int lesson_close_up_joint(int index) {
  return steps()[static_cast<std::size_t>(std::clamp(index, 0, lesson_step_count() - 1))].setup.close_up_joint;
}

void apply_lesson_step(ViewerApp& app, int index, float aspect) {
  index = std::clamp(index, 0, lesson_step_count() - 1);
  const StepSetup& s = steps()[static_cast<std::size_t>(index)].setup;
  std::string note = select_subject(app, s, index, aspect);
  app.set_lesson_step(index, std::move(note));  // before the framing: the lesson window takes its share of the view
  app.selection() = Selection{};

  const int heat_joint = app.settings().display.heat_joint;  // the panel's choice, kept
  app.settings().display = s.show;
  app.settings().display.heat_joint = heat_joint;
  app.settings().bind_pose = s.bind;
  app.settings().weights = {};  // the model's own, whatever the panel chose
  app.settings().split = s.split;
  app.settings().split_differs = s.split_differs;
  app.settings().split_left = s.split_left;
  app.settings().split_right = s.split_right;
  app.settings().split_weights = s.split_weights;
  app.animation().held_blink = app.can_blink() ? s.blink : 0.0f;
  if (Player* p = app.player()) {
    const Model& m = p->model();
    const int clip = s.clip ? m.find_clip(s.clip) : 0;
    if (clip >= 0 && clip < static_cast<int>(m.clips.size())) p->play(clip);
    p->seek_frame(std::min(s.frame, last_frame(*p)));
    p->set_playing(s.playing);
  }
  // The three-quarter view; the cat from its right side (from behind, its head
  // would hide its body), framed over its whole clip in the part of the view left free.
  gpu::ViewDirection direction = s.direction;
  if (s.subject == Subject::cat) direction.yaw_degrees -= 90.0f;
  app.look_from(direction, aspect);
  app.update(0.0);
  if (s.close_up_joint >= 0 && s.close_up_joint < static_cast<int>(app.pose().global.size()))
    close_up(app, app.pose().global[static_cast<std::size_t>(s.close_up_joint)].translation,
             s.close_up_radii * app.cylinder_params().radius, direction, aspect);
  report_lesson_step(index + 1, lesson_step_count(), lesson_step(index).name, lesson_step(index).title);
}

void move_lesson(ViewerApp& app, int direction, float aspect) {
  const int next = app.lesson_step() >= 0 ? app.lesson_step() + direction : std::max(app.lesson_left_at(), 0);
  if (next < 0 || next >= lesson_step_count()) return;
  try {
    apply_lesson_step(app, next, aspect);
  } catch (const std::exception& e) {  // a model that cannot load: say so, keep the viewer
    std::fprintf(stderr, "skinlab: %s\n", e.what());
  }
}

void leave_lesson(ViewerApp& app) {
  if (app.lesson_step() < 0) return;
  app.leave_lesson();
  report_left_lesson();
}

}  // namespace skinlab::viewer
