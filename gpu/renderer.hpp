#pragma once
// The GPU renderer: everything the viewer and `skinlab-cli render` draw.
//
//   Renderer renderer;                          // needs a current 3.3 context
//   RenderModel model = renderer.upload(m, load_model_textures(m));  // per model (core/io decodes the textures)
//   renderer.begin_frame({camera, size, display, ground_under(model.motion_bounds())});
//   renderer.draw_model(model, pose);           // any number of models/instances per frame
//   renderer.end_frame();
//
// The parts, one file each: skinning_programs (the GPU skinning programs and
// their joint limits), mesh_uniforms and shader_interface (what the mesh shaders
// take), model_upload (RenderModel: buffers, materials, textures), ground,
// skeleton_overlay, gpu_timer, transform_feedback; this file begins, draws and
// ends frames.
//
// GPU skinning, one program per method and model, chosen per frame by
// DisplayOptions::method:
// - lbs: the pose's skinning matrices S_j = T_j B_j^-1 go to one uniform array
//   sized for the model (`uniform mat4 u_skinning[MAX_JOINTS]`), uploaded straight
//   from Pose::skinning; the vertex shader blends six (joint, weight) pairs.
// - dqs: the same S_j as unit dual quaternions (skinning_dual_quaternions into the
//   RenderModel's array sized at upload), `uniform vec4 u_dual_quaternions[2 *
//   MAX_JOINTS]`: half the uniforms, so twice the joints fit. The shader blends
//   them with the CPU's sign alignment (to the vertex's most-weighted joint).
//   A joint's uniform scale rides in its dual quaternion (core's with_scale); a
//   model whose joints have non-uniform scale or shear is refused with
//   dual_quaternion_refusal's message (see skinning_refusal below).
// CPU skinning: skin() (core/skin/skin.hpp, by DisplayOptions::method) into the
// RenderModel's preallocated arrays, one buffer update, the static (unskinned)
// program. No path allocates per frame.
//
// cor's per-vertex centres come from the CentresSource the RenderModel was
// uploaded with (a cache its owner holds, and sigma; core/skin/centres_cache.hpp)
// on their first use, then the RenderModel holds them: no lookup per frame.
//
// Transform feedback (skin_on_gpu) captures the skinned model-space position and
// normal out of the same program draw_model() uses, for either method, so the
// GPU's deformation can be compared number by number with the CPU reference.
//
// Split view (the viewer's LBS | DQS): FrameSettings::origin and size name the
// part of the framebuffer a frame draws into (viewport and scissor), so two
// begin_frame/draw_model/end_frame passes over one framebuffer, with a different
// display.method each, draw the same pose side by side; split_view() makes the
// two settings. Many instances of one model in a frame (a crowd: `bench gpu`
// draws 64 cats, each at its own phase of the walk): call draw_model once per
// instance with its own pose and placement between one begin_frame/end_frame;
// GPU skinning re-uploads only the matrices. (The CPU path shares the
// RenderModel's one deformed buffer, so it re-skins and re-uploads per call.)
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/anim/pose.hpp"
#include "core/model/model.hpp"
#include "core/model/model_textures.hpp"
#include "gpu/camera.hpp"
#include "gpu/display_options.hpp"
#include "gpu/gl.hpp"
#include "gpu/ground.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/mesh_uniforms.hpp"
#include "gpu/model_upload.hpp"
#include "gpu/skinning_programs.hpp"

namespace skinlab::gpu {

struct FrameSettings {
  OrbitCamera camera;
  glm::ivec2 size{800, 600};  // viewport in pixels (the framebuffer's size for a whole-window frame)
  DisplayOptions display;
  Ground ground;
  glm::vec3 background{0.17f, 0.18f, 0.21f};
  // The viewport's lower-left corner in the framebuffer, in pixels from its
  // bottom-left (GL's convention). begin_frame clears only the viewport (scissor)
  // and keeps drawing inside it until end_frame. Last, so {camera, size, display,
  // ground} still reads as before.
  glm::ivec2 origin{0, 0};
};

// The two halves of `whole` for a side-by-side comparison: [0] the left half
// (width / 2) with display.method = lbs, [1] the right half (the rest of the
// width) with dqs; camera, display and ground otherwise as in `whole`. Draw each
// with its own begin_frame/draw_model/end_frame into the same framebuffer.
// Any two methods may share the view (LBS | DQS by default, DQS | CoR, LBS | CoR).
std::array<FrameSettings, 2> split_view(const FrameSettings& whole,
                                        SkinningMethod left_method = SkinningMethod::linear_blend,
                                        SkinningMethod right_method = SkinningMethod::dual_quaternion);

// Per-frame costs of the last draw_model, for the viewer's "frame time of each
// skinning path". CPU times are wall-clock; gpu_ms comes from a GL_TIME_ELAPSED
// query of an earlier frame (-1 until one is available), so it never stalls.
struct FrameTimings {
  double cpu_skinning_ms = 0.0;  // skin(), by the frame's method (CPU path only)
  double upload_ms = 0.0;        // uniform upload, dual quaternions included (GPU path), or buffer update (CPU path)
  double submit_ms = 0.0;        // issuing the draw calls
  double gpu_ms = -1.0;
};

class Renderer {
 public:
  Renderer();  // compiles the model-independent programs; throws Error
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // RenderModel(model, textures): uploads `model` (kept by reference: it must
  // outlive the RenderModel) with its decoded textures and builds its skinning
  // programs. Throws Error when the model has more joints than
  // max_skinning_joints(dqs). Textures come decoded from the caller (core/io's
  // load_model_textures, which throws when Model::texture_path cannot be read
  // and lists an imported mesh's unreadable texture in RenderModel::warnings()).
  // cor's centres come from `centres` (RenderModel's constructor says how).
  RenderModel upload(const Model& model, const ModelTextures& textures, CentresSource centres = {});

  // Why draw_model (and skin_on_gpu) would refuse `model` in `pose` with this
  // skinning and method, or nothing: GPU lbs for a model with more joints than
  // max_skinning_joints(lbs); dqs for joints that are not rigid (the message of
  // dual_quaternion_refusal, naming the joint); cor likewise
  // (centres_of_rotation_refusal), or beyond max_skinning_joints(cor) on the GPU. Allocates only when it refuses:
  // cheap enough to ask every frame before drawing.
  static std::optional<std::string> skinning_refusal(const RenderModel& model, const Pose& pose, Skinning skinning,
                                                     SkinningMethod method);

  // Clears, sets the viewport and camera, draws the ground. Draws into whatever
  // framebuffer is bound (a window's, or a Framebuffer). A frame left open by a
  // draw_model that threw is closed first.
  void begin_frame(const FrameSettings& settings);
  // The model in `pose` (from evaluate_pose / evaluate_bind_pose) placed by
  // `placement` (model to world; rigid, or uniformly scaled), with the frame's
  // display options: mesh, wireframe, bind ghost, skeleton, joint axes. Throws
  // Error with skinning_refusal's message when the method cannot draw it.
  void draw_model(RenderModel& model, const Pose& pose, const glm::mat4& placement = glm::mat4(1.0f));
  // The CPU path with vertices deformed by the caller (another method, such as
  // dual quaternions on the CPU): `positions` and `normals` in the mesh's order;
  // `pose` still places the skeleton overlay. Ignores display.skinning.
  void draw_model_deformed(RenderModel& model, const Pose& pose, std::span<const glm::vec3> positions,
                           std::span<const glm::vec3> normals, const glm::mat4& placement = glm::mat4(1.0f));
  // Bones given by their ends, two points each (the lab's extract_bones, Q11), drawn
  // as display.skeleton draws bones, over what this frame drew: a second skeleton in
  // a view (the lab's student's over the reference's).
  void draw_bones(RenderModel& model, std::span<const glm::vec3> ends, const glm::mat4& placement = glm::mat4(1.0f));
  // Replaces `model`'s weights on the GPU (MeshBuffers::update_weights): for a
  // model drawn by draw_model_deformed alone, whose weights then only colour it
  // (the lab's error view: a value per vertex as joint 0's weight, the heat map).
  void replace_weights(RenderModel& model, const SkinWeights& weights);
  // `mesh` as its buffers hold it (the rest vertices, no skinning: meshes skinned
  // once beforehand), lit untextured clay, with the static program: the bound
  // for GPU skinning in `skinlab-cli bench gpu`.
  void draw_mesh(const MeshBuffers& mesh, const glm::mat4& placement = glm::mat4(1.0f));
  void end_frame();  // restores GL state; check_gl("drawing a frame")
  // Fills a part of the bound framebuffer (GL's pixels from the bottom-left) with
  // `colour`, outside any frame: no time query, nothing drawn.
  void clear(glm::ivec2 origin, glm::ivec2 size, const glm::vec3& colour);

  const FrameTimings& timings() const { return timings_; }

  // GPU skinning by `method` read back by transform feedback from the program
  // draw_model uses: skinned positions and normals (model space, normals unit
  // length) in the mesh's vertex order. `positions` and `normals` are resized to
  // the vertex count. Throws Error with skinning_refusal's message.
  void skin_on_gpu(RenderModel& model, const Pose& pose, std::vector<glm::vec3>& positions,
                   std::vector<glm::vec3>& normals, SkinningMethod method = SkinningMethod::linear_blend);

 private:
  void draw(RenderModel& model, const Pose& pose, const glm::vec3* positions, const glm::vec3* normals,
            const glm::mat4& placement);
  const MeshUniformLocations& deform(RenderModel& model, const Pose& pose, const glm::vec3* positions,
                                     const glm::vec3* normals);
  void draw_surface(const RenderModel& model, const MeshUniformLocations& u);
  void draw_wireframe(const RenderModel& model, const MeshUniformLocations& u);
  void draw_bind_ghost(const RenderModel& model, const glm::mat4& placement);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FrameTimings timings_;
};

}  // namespace skinlab::gpu
