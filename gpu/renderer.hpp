#pragma once
// The GPU renderer: everything the viewer and `skinlab-cli render` draw.
//
//   Renderer renderer;                          // needs a current 3.3 context
//   RenderModel model = renderer.upload(m);     // per model: buffers, texture, skinning program
//   renderer.begin_frame({camera, size, display, ground_under(model.motion_bounds())});
//   renderer.draw_model(model, pose);           // any number of models/instances per frame
//   renderer.end_frame();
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
// CPU skinning: skin_linear_blend or skin_dual_quaternion into the RenderModel's
// preallocated arrays, one buffer update, the static (unskinned) program. No path
// allocates per frame.
//
// Transform feedback (skin_on_gpu) captures the skinned model-space position and
// normal out of the same program draw_model() uses, for either method, so the
// GPU's deformation can be compared number by number with the CPU reference.
//
// Split view (the viewer's LBS | DQS): FrameSettings::origin and size name the
// part of the framebuffer a frame draws into (viewport and scissor), so two
// begin_frame/draw_model/end_frame passes over one framebuffer, with a different
// display.method each, draw the same pose side by side; split_view() makes the
// two settings. Many instances (issue 8): call draw_model once per instance with
// its own pose and placement between one begin_frame/end_frame; GPU skinning
// re-uploads only the matrices. (The CPU path shares the RenderModel's one
// deformed buffer, so it re-skins and re-uploads per call.)
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"
#include "core/anim/pose.hpp"
#include "gpu/camera.hpp"
#include "gpu/display_options.hpp"
#include "gpu/gl.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/texture.hpp"

namespace skinlab::gpu {

// The largest joint count the skinning uniform array can hold on the current
// context: (GL_MAX_VERTEX_UNIFORM_COMPONENTS - the shader's other uniforms) / 16
// for lbs (a mat4 per joint), / 8 for dqs (two vec4 per joint).
int max_skinning_joints(SkinningMethod method = SkinningMethod::linear_blend);

// A grid plane y = height under the model, centred on `center` (x, z).
struct Ground {
  float height = 0.0f;
  glm::vec2 center{0.0f};
  float half_size = 100.0f;
  float cell = 10.0f;  // grid spacing
};
// Just under `bounds`, a few times its size, with a round grid spacing.
Ground ground_under(const Bounds& bounds);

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
std::array<FrameSettings, 2> split_view(const FrameSettings& whole);

// Per-frame costs of the last draw_model, for the viewer's "frame time of each
// skinning path". CPU times are wall-clock; gpu_ms comes from a GL_TIME_ELAPSED
// query of an earlier frame (-1 until one is available), so it never stalls.
struct FrameTimings {
  double cpu_skinning_ms = 0.0;  // skin_linear_blend / skin_dual_quaternion (CPU path only)
  double upload_ms = 0.0;        // uniform upload, dual quaternions included (GPU path), or buffer update (CPU path)
  double submit_ms = 0.0;        // issuing the draw calls
  double gpu_ms = -1.0;
};

// One model's GPU side. Move-only; made by Renderer::upload, used with the same
// Renderer, destroyed while its context is current.
class RenderModel {
 public:
  RenderModel() = default;
  RenderModel(RenderModel&&) noexcept;
  RenderModel& operator=(RenderModel&&) noexcept;
  ~RenderModel();

  const Model& model() const { return *model_; }
  int joint_count() const { return joint_count_; }
  bool has_texture() const { return !textures_.empty(); }
  // What a material range draws: the mesh uniforms that change from one to the next.
  struct Material {
    std::size_t first_index = 0, index_count = 0;  // into the mesh's indices
    glm::vec3 colour{0.78f, 0.74f, 0.68f};         // untextured (or with textures off)
    glm::vec3 tint{1.0f};                          // what its texture is multiplied by
    int texture = -1;                              // into the model's textures, or none
  };
  // One per mesh of an imported file, with its colour and texture; otherwise one
  // for the whole mesh (the model's texture, else clay).
  const std::vector<Material>& materials() const { return materials_; }
  // Textures that could not be read (the material is then drawn in its colour),
  // one line each naming the file.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Rest-pose bounds, and bounds over (a sample of) every clip: the region the
  // camera frames and the ground sits under, the same for every frame.
  const Bounds& rest_bounds() const { return rest_bounds_; }
  const Bounds& motion_bounds() const { return motion_bounds_; }
  // A sample of the surface's vertices over those poses, for frame_points().
  const std::vector<glm::vec3>& framing_points() const { return framing_points_; }
  // Whether this model has a GPU program for `method`: dqs always; lbs when the
  // joints fit max_skinning_joints(lbs) (a model between the two limits is drawn
  // by dqs on the GPU, and by lbs on the CPU only).
  bool has_gpu_program(SkinningMethod method) const;
  static constexpr int kMeshUniformSlots = 12;  // room for renderer.cpp's mesh uniform locations

 private:
  friend class Renderer;
  const Model* model_ = nullptr;
  int joint_count_ = 0;
  Bounds rest_bounds_, motion_bounds_;
  std::vector<glm::vec3> framing_points_;
  MeshBuffers buffers_;
  std::vector<Material> materials_;
  std::vector<Texture2D> textures_;
  std::vector<std::string> warnings_;
  ShaderProgram skinned_;  // LBS, u_skinning[joint_count], with transform feedback varyings; may be absent
  GLint skinned_matrices_ = -1;
  GLint skinned_uniforms_[kMeshUniformSlots] = {};  // the mesh uniforms' locations in skinned_ (renderer.cpp)
  std::string lbs_too_many_joints_;  // why skinned_ is absent, or empty
  ShaderProgram dual_quaternion_;    // DQS, u_dual_quaternions[2 * joint_count], same feedback varyings
  GLint dual_quaternion_array_ = -1;
  GLint dual_quaternion_uniforms_[kMeshUniformSlots] = {};
  std::vector<DualQuaternion> dual_quaternions_;  // the pose's, sized at upload
  Pose bind_pose_;  // for the bind ghost
  // CPU path scratch, sized once at upload.
  std::vector<glm::vec3> cpu_positions_, cpu_normals_;
  // Transform feedback targets (skin_on_gpu: positions, normals), created on first use.
  GLuint feedback_buffers_[2] = {0, 0};
  // Skeleton overlay vertices (position + colour), sized for the joint count.
  std::vector<float> overlay_vertices_;
  void release_feedback();
};

class Renderer {
 public:
  Renderer();  // compiles the model-independent programs; throws Error
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `model` (kept by reference: it must outlive the RenderModel) and
  // builds its skinning programs. Throws Error when the model has more joints
  // than max_skinning_joints(dqs), or when its texture (Model::texture_path)
  // cannot be read; an imported mesh's texture that cannot be read leaves that
  // mesh in its material colour, with a line in RenderModel::warnings().
  RenderModel upload(const Model& model);

  // Why draw_model (and skin_on_gpu) would refuse `model` in `pose` with this
  // skinning and method, or nothing: GPU lbs for a model with more joints than
  // max_skinning_joints(lbs); dqs for joints that are not rigid (the message of
  // dual_quaternion_refusal, naming the joint). Allocates only when it refuses:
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
  const GLint* use_gpu_skinning(RenderModel& model, const Pose& pose, SkinningMethod method);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FrameTimings timings_;
};

}  // namespace skinlab::gpu
