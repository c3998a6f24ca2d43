#include "app/viewer/lesson.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <span>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/common/usage_error.hpp"
#include "app/viewer/script_output.hpp"
#include "core/analysis/framing.hpp"
#include "core/error.hpp"
#include "core/skin/skin.hpp"

namespace skinlab::viewer {

namespace {

enum class Subject { cylinder, cat };

// What a step shows; everything not named is off.
struct StepSetup {
  Subject subject = Subject::cylinder;
  CylinderWeights weights = CylinderWeights::linear;
  float band = CylinderParams{}.band;  // the smooth weights' band width
  const char* clip = nullptr;          // null: the model's first clip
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
  bool split_outlines = false;  // each half outlines the other's surface
  std::array<WeightSet, 2> split_weights{WeightSet{}, WeightSet{WeightMethod::heat}};
  // A close-up of one joint instead of the whole model (-1): the cube of this many
  // tube radii about it framed, from `direction`; its centre moved this many radii
  // out of the bend (away from both bones: the outer elbow).
  int close_up_joint = -1;
  float close_up_radii = 0.0f;
  float close_up_outward = 0.0f;
  // The eyelids' skin framed close instead (the blink), the face seen from its front
  // three-quarter rather than from `direction`.
  bool close_up_eyelids = false;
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
       with([](StepSetup& s) {
         s.bind = true;
         s.show.wireframe = true;
       })},
      {{"bind-skeleton", "The bind skeleton", "Q7-Q8, Q11-Q12",
        "Three joints on the axis, at z = 0, 25 and 50, none rotated. Each joint's frame is stored relative to its "
        "parent: joint 1 sits 25 along z from joint 0, joint 2 another 25 from joint 1. Bones join each joint to "
        "its parent. L_j: joint j's local frame, a rotation q (a unit quaternion, 1 for none) and a translation t.",
        "L_1 = (q = 1, t = (0, 0, 25)),  L_2 = (q = 1, t = (0, 0, 25))"},
       with([](StepSetup& s) {
         s.bind = true;
         s.show.mesh = false;
         s.show.wireframe = true;
         s.show.skeleton = true;
         s.show.joint_axes = true;
       })},
      {{"local-global", "Local and global frames", "Q9-Q10",
        "A local frame says where a joint is seen from its parent; the global frame says where it is in the world. "
        "Walking from the root down, each global frame G_j is the global frame of its parent p(j) composed with the "
        "local one; q* is the conjugate of q. "
        "Click joint 1 or 2 to read L_j and G_j side by side: at key 2 joint 1 turns 60 degrees, and joint 2, "
        "unrotated locally, is carried along.",
        "G_j = G_p(j) L_j:   q_j = q_p q_l,   t_j = t_p + q_p t_l q_p*   (q_l, t_l: L_j's)"},
       with([](StepSetup& s) {
         s.frame = 2.0;
         s.show.mesh = false;
         s.show.skeleton = true;
         s.show.joint_axes = true;
         s.show.bind_ghost = true;
       })},
      {{"animated-skeleton", "The animated skeleton", "Q13-Q15",
        "The bend clip: four key poses k = 0 to 3, joint 1 turned by 0, 30, 60 and 90 degrees about x. The arrow "
        "keys step from key to key, Space plays them in a loop.",
        "L_1(k) = (rotation of 30 k degrees about x, (0, 0, 25)),  k = 0, 1, 2, 3"},
       with([](StepSetup& s) {
         s.frame = 1.0;
         s.show.mesh = false;
         s.show.skeleton = true;
         s.show.joint_axes = true;
       })},
      {{"rigid-weights", "Rigid weights", "Q16",
        "Each vertex p follows one joint: its weight w_j(p) is 1 for joint 0 below z = 25, 1 for joint 1 above. "
        "The colours show which joint owns each vertex.",
        "w_0(p) = 1 if z < L/2, else 0;   w_1 = 1 - w_0"},
       with([](StepSetup& s) {
         s.weights = CylinderWeights::rigid;
         s.bind = true;
         s.show.colouring = C::weights;
         s.show.skeleton = true;
       })},
      {{"skinning", "Skinning", "Q17-Q19",
        "To move a vertex with its joint, first undo the joint's bind frame (bring the vertex into the joint's own "
        "frame), then apply the joint's current frame. B_j is joint j's bind (rest) global frame, G_j its current "
        "one, p0 the vertex at rest. With rigid weights the two halves turn apart as solid pieces: seen along the "
        "axis the joint turns about, each half in its joint's colour, the band of triangles joining them tears open "
        "into a wedge on the outside of the bend, and the halves cut into each other inside. Click a vertex to see "
        "S_j p0.",
        "S_j = G_j B_j^-1,   p = S_j p0"},
       with([](StepSetup& s) {
         s.weights = CylinderWeights::rigid;
         s.frame = 2.0;
         s.show.skeleton = true;
         s.show.colouring = gpu::Colouring::weights;  // each half in its joint's colour, the torn band between
         // Along the axis joint 1 turns about (x), close: the wedge where the halves part.
         s.close_up_joint = 1;
         s.close_up_radii = 2.0f;
         s.close_up_outward = 1.2f;
         s.direction = {90.0f, 0.0f};
       })},
      {{"linear-weights", "Linear weights", "Q20",
        "Let joint 0's weight fall from 1 to 0 along the tube while joint 1's rises from 0 to 1: each vertex moves "
        "to the weighted average of where its joints would take it, and the tube bends smoothly.",
        "p = sum_j w_j S_j p0,   w_1 = z / L,  w_0 = 1 - w_1"},
       with([](StepSetup& s) {
         s.frame = 2.0;
         s.show.colouring = C::weights;
         s.show.skeleton = true;
       })},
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
       with([](StepSetup& s) {
         s.frame = 1.5;
         s.playing = true;
         s.show.skeleton = true;
       })},
      {{"cat-rest", "The cat at rest", "Q24",
        "The cat's mesh as modelled, undeformed: the rest (bind) geometry that every pose starts from.",
        "p = p0   (S_j = identity in the bind pose)"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.bind = true;
       })},
      {{"cat-skeleton", "The cat's skeleton", "Q24",
        "The bind skeleton inside the rest mesh: each joint's bind frame B_j, read from the .skeleton file. Click "
        "a joint to see its frames.",
        "B_j = G_j in the bind pose"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.bind = true;
         s.show.mesh = false;
         s.show.wireframe = true;
         s.show.skeleton = true;
       })},
      {{"cat-animation", "The cat's animation", "Q24",
        "The skeleton alone, played from the clip's local frames: every joint's global frame is rebuilt from the "
        "root each frame.",
        "G_j(t) = G_p(j)(t) L_j(t)"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.playing = true;
         s.show.mesh = false;
         s.show.skeleton = true;
         s.show.bind_ghost = true;
       })},
      {{"cat-surface", "The cat's deformed surface", "Q24",
        "Now the surface follows the skeleton: each vertex blends the skinning frames of up to six joints, each "
        "with its weight w_j (the weights of a vertex add up to 1).",
        "p = sum_j w_j G_j B_j^-1 p0"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.playing = true;
       })},
      {{"cat-weights", "The cat's weights", "Q25",
        "Each joint j has its colour colour_j; a vertex shows its joints' colours mixed by its weights w_j. Pick one "
        "joint in the panel's list to see its weight alone as a heat map.",
        "colour(p) = sum_j w_j colour_j"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.frame = 8.0;
         s.show.colouring = C::weights;
         s.show.skeleton = true;
       })},
      {{"blink", "The blink", "Q27",
        "The eyelids turn shut on top of whatever the cat plays: an additive layer on the eyelid joints, added to "
        "the clip's local frames before the global ones are built: the lid's frame from the clip, L_clip, is "
        "composed with the blink's turn D_blink scaled by a. B blinks; the panel's slider holds them shut.",
        "L_lid = L_clip D_blink(a),   a from 0 (open) to 1 (shut)"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.blink = 1.0f;
         s.needs_eyelids = true;
         s.close_up_eyelids = true;  // the head, close: the lids shut over the eyes
       })},
      {{"gpu-cpu", "GPU against CPU", "Q28",
        "On the GPU the vertex shader does the blend: the J skinning matrices go up as a uniform array S, the "
        "joints j_i and weights w_i ride with each vertex. The CPU path computes the same sum and uploads the "
        "vertices. Click a "
        "vertex: the inspector reads back what the GPU drew and shows its difference from the CPU's.",
        "uniform mat4 S[J];   p = sum_i w_i S[j_i] p0   (per vertex, in the shader)"},
       with([](StepSetup& s) {
         s.subject = Subject::cat;
         s.frame = 8.0;
         s.show.skeleton = true;
       })},
      {{"lbs-dqs", "LBS against DQS", "beyond the sheet",
        "Averaging matrices is not a rotation: where joints twist apart, the linear blend pinches the surface into "
        "a candy wrapper (left: the twist clip at 180 degrees). Dual quaternion skinning (right) blends the frames "
        "as unit dual quaternions D_j and stays rigid, so the tube keeps its thickness. s_j = +1 or -1 puts every "
        "D_j on the same side as the first (their real parts' dot product >= 0), so the blend takes the short way.",
        "LBS: p = (sum w_j S_j) p0     DQS: p = normalize(sum s_j w_j D_j) p0"},
       with([](StepSetup& s) {
         s.clip = "twist";
         s.frame = 3.0;
         s.split = true;
         s.show.skeleton = true;
       })},
      {{"dqs-cor", "DQS against CoR", "beyond the sheet",
        "Dual quaternions turn a vertex rigidly about the joint, so at a bend the outer side keeps its rest "
        "distance from the joint and bulges out of the elbow. Optimized centres of rotation (Le and Hodgins 2016) "
        "give each vertex a centre p*, computed once from the rest mesh: the mean of the rest triangles' centres "
        "v_t, each counted by its area a_t and by s(w, w_t), how much its weights w_t resemble the vertex's w. The "
        "vertex turns about p* by the blended quaternion q while p* moves by the linear blend: "
        "no candy wrapper, no bulge. Left DQS, right CoR, the bend at 90 degrees, the outer elbow close up from the "
        "side, each half outlined by the other method in its colour: the knob on the outer corner is the DQS bulge, "
        "beyond CoR's round.",
        "CoR: p = R(q) (p0 - p*) + sum w_j S_j p*,   q = normalize(sum s_j w_j q_j),   "
        "p* = sum_t s(w, w_t) a_t v_t / sum_t s(w, w_t) a_t"},
       with([](StepSetup& s) {
         s.weights = CylinderWeights::smooth;
         s.band = 20.0f;  // a wide blend: DQS's knob stands out from CoR's round
         s.clip = "bend";
         s.frame = 3.0;
         s.split = true;
         s.split_left = SkinningMethod::dual_quaternion;
         s.split_right = SkinningMethod::centres_of_rotation;
         s.split_outlines = true;  // the two silhouettes over each other
         s.show.skeleton = true;
         // The outer elbow from the side, across the bend (about x), large: its outline is
         // where DQS bulges into a knob and CoR stays round.
         s.close_up_joint = 1;
         s.close_up_radii = 1.2f;
         s.close_up_outward = 0.8f;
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
  throw UsageError("--lesson expects a step's number (1 to " + std::to_string(lesson_step_count()) + ") or name (" +
                   lesson_step_names() + "), not '" + text + "'");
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
    wanted.band = s.band;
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

namespace {

// The camera framing `points` in the part of the view the panels leave free, from
// `direction`, each side of it `margin` of the region's width and height kept clear.
void frame_close_up(ViewerApp& app, std::span<const glm::vec3> points, const gpu::ViewDirection& direction,
                    float margin, float aspect) {
  gpu::ViewRegion r = app.framing_region();
  const float dx = margin * (r.right - r.left), dy = margin * (r.top - r.bottom);
  r = {r.left + dx, r.right - dx, r.bottom + dy, r.top - dy};
  const float fov = app.camera().fov_y_degrees;
  app.camera() = gpu::frame_points(points, app.view_aspect(aspect), r, direction);
  app.camera().fov_y_degrees = fov;
}

// The cube of half side `radii` tube radii about joint `joint`, moved `outward`
// radii out of its bend (away from its parent's and its child's bones), framed.
void close_up_on_joint(ViewerApp& app, int joint, float radii, float outward, const gpu::ViewDirection& direction,
                       float aspect) {
  const Pose& pose = app.pose();
  const std::vector<int>& parents = app.model()->skeleton.parents;
  const glm::vec3 at = pose.global[static_cast<std::size_t>(joint)].translation;
  glm::vec3 bones(0.0f);  // the two bones' directions from the joint, summed
  for (std::size_t j = 0; j < parents.size(); ++j)
    if (parents[j] == joint || static_cast<int>(j) == parents[static_cast<std::size_t>(joint)]) {
      const glm::vec3 d = pose.global[j].translation - at;
      if (glm::length(d) > 0.0f) bones += glm::normalize(d);
    }
  const float r = app.cylinder_params().radius;
  const glm::vec3 centre = glm::length(bones) > 1e-4f ? at - outward * r * glm::normalize(bones) : at;
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(centre + radii * r * glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
  frame_close_up(app, corners, direction, 0.0f, aspect);
}

// The skin the eyelids move (skinned as the pose shows it) and a head's breadth
// around it, as `skinlab-cli render --focus` frames a joint (core/analysis/framing.hpp),
// seen from the front three-quarter of the face: the face's forward, from the head
// (the lids' parent) to the lids, turned 30 degrees to the side and 10 up.
void close_up_on_eyelids(ViewerApp& app, float aspect) {
  const Model& m = *app.model();
  const std::vector<int>& lids = app.blink_rig().joints;
  if (lids.empty()) return;
  std::vector<glm::vec3> positions, normals;
  skin(m, app.pose(), SkinningMethod::linear_blend, positions, normals);
  std::vector<glm::vec3> skin_points;
  for (const std::size_t v : vertices_weighted_to(m.weights, lids)) skin_points.push_back(positions[v]);
  if (skin_points.empty()) return;
  const glm::vec3 lids_at = compute_bounds(skin_points).center();
  const int head = m.skeleton.parents[static_cast<std::size_t>(lids[0])];
  const glm::vec3 forward =
      head >= 0 ? lids_at - app.pose().global[static_cast<std::size_t>(head)].translation : glm::vec3(0.0f, 0.0f, 1.0f);
  const float yaw = glm::degrees(std::atan2(forward.x, forward.z)) + 30.0f;
  frame_close_up(app, joint_focus_points(m, std::move(skin_points)), {yaw, 10.0f}, kFocusMargin, aspect);
}

}  // namespace

std::vector<int> lesson_close_up_joints(const ViewerApp& app, int index) {
  const StepSetup& s = steps()[static_cast<std::size_t>(std::clamp(index, 0, lesson_step_count() - 1))].setup;
  if (s.close_up_eyelids) return app.blink_rig().joints;
  if (s.close_up_joint >= 0) return {s.close_up_joint};
  return {};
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
  app.settings().split_outlines = s.split_outlines;
  app.settings().split_weights = s.split_weights;
  // --lab: a step without a comparison of its own shows the student's result for it
  // beside the reference's (the cat's too: the lab follows the model shown); not the
  // blink's (Q27), which no lab function makes: the lab's poses have none.
  if (app.lab() && !s.split && s.blink == 0.0f) {
    app.settings().split = true;
    app.settings().split_differs = SplitSetting::lab;
  }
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
    close_up_on_joint(app, s.close_up_joint, s.close_up_radii, s.close_up_outward, direction, aspect);
  if (s.close_up_eyelids && app.can_blink()) close_up_on_eyelids(app, aspect);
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
