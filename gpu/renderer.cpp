#include "gpu/renderer.hpp"

#include <algorithm>
#include <chrono>

#include "core/error.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/skin.hpp"
#include "gpu/gpu_timer.hpp"
#include "gpu/skeleton_overlay.hpp"

namespace skinlab::gpu {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int colouring_of(const DisplayOptions& d) {
  switch (d.colouring) {
    case Colouring::weights: return colouring_mode::weights;
    case Colouring::heatmap: return colouring_mode::heatmap;
    case Colouring::given: return colouring_mode::given;
    case Colouring::shaded: break;
  }
  return colouring_mode::shaded;
}

// cor's per-vertex centres for the model: found in the cache the render model was
// uploaded with (computed once per rest mesh, weights and sigma) on their first
// use, then held with the render model, as the uploaded buffer is: a lookup
// fingerprints the mesh and weights, not a thing to do once a frame on the CPU path.
const CentresOfRotation& held_centres(std::shared_ptr<const CentresOfRotation>& held, const CentresSource& source,
                                      const Model& model) {
  if (!held) held = source.model_centres(model);
  return *held;
}

// The per-vertex centres of a method that needs them (cor), uploaded on its first use for the model.
void upload_centres_if_needed(MeshBuffers& buffers, std::shared_ptr<const CentresOfRotation>& held,
                              const CentresSource& source, const Model& model, SkinningMethod method) {
  if (skinning_method_info(method).needs.centres && !buffers.has_centres())
    buffers.set_centres(held_centres(held, source, model).centres);
}

void check_pose(const RenderModel& rm, const Pose& pose) {
  const auto joints = static_cast<std::size_t>(rm.joint_count());
  if (pose.skinning.size() != joints || pose.global.size() != joints)
    throw Error(rm.model().name + ": the pose has " + std::to_string(pose.skinning.size()) + " joints, the model " +
                std::to_string(rm.joint_count()));
}

// The scene's camera and light for a viewport of `size` pixels.
SceneUniforms scene_of(const OrbitCamera& camera, glm::ivec2 size) {
  SceneUniforms s;
  s.view_projection = view_projection_matrix(camera, static_cast<float>(size.x) / static_cast<float>(size.y));
  s.eye = eye_position(camera);
  // A key light above and to the left of the viewer, fixed to the camera.
  const glm::mat3 camera_to_world = glm::transpose(glm::mat3(view_matrix(camera)));
  s.light_direction = glm::normalize(camera_to_world * glm::vec3(-0.45f, 0.75f, 0.55f));
  return s;
}

// Blending for see-through passes (wireframe, bind ghost), on for one scope.
struct AlphaBlend {
  AlphaBlend() {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  ~AlphaBlend() { glDisable(GL_BLEND); }
  AlphaBlend(const AlphaBlend&) = delete;
  AlphaBlend& operator=(const AlphaBlend&) = delete;
};

}  // namespace

std::array<FrameSettings, 2> split_view(const FrameSettings& whole, SkinningMethod left_method,
                                        SkinningMethod right_method) {
  std::array<FrameSettings, 2> halves{whole, whole};
  const int left = whole.size.x / 2;
  halves[0].size.x = std::max(left, 1);
  halves[0].display.method = left_method;
  halves[1].origin.x = whole.origin.x + left;
  halves[1].size.x = std::max(whole.size.x - left, 1);
  halves[1].display.method = right_method;
  return halves;
}

// The programs are built on first use: a first frame that shows neither the
// ground, the skeleton nor the CPU path compiles none of them (tens of
// milliseconds each on llvmpipe).
struct Renderer::Impl {
  std::optional<ShaderProgram> static_mesh_program;  // without skinning: the CPU path and the bind ghost
  MeshUniformLocations static_uniforms{};
  std::optional<GroundPass> ground_pass;
  std::optional<SkeletonOverlay> skeleton_overlay;
  GpuTimer timer;

  // The static program in use; its uniforms' locations.
  const MeshUniformLocations& use_static_mesh() {
    if (!static_mesh_program) {
      static_mesh_program = mesh_program();
      static_uniforms = locate_mesh_uniforms(*static_mesh_program);
    }
    static_mesh_program->use();
    return static_uniforms;
  }
  GroundPass& ground() { return ground_pass ? *ground_pass : ground_pass.emplace(); }
  SkeletonOverlay& overlay() { return skeleton_overlay ? *skeleton_overlay : skeleton_overlay.emplace(); }

  FrameSettings frame;
  SceneUniforms scene;
  bool in_frame = false;
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) { check_gl("renderer set-up"); }

Renderer::~Renderer() = default;

RenderModel Renderer::upload(const Model& model, const ModelTextures& textures, CentresSource centres) {
  return RenderModel(model, textures, centres);
}

std::optional<std::string> Renderer::skinning_refusal(const RenderModel& rm, const Pose& pose, Skinning skinning,
                                                      SkinningMethod method) {
  if (skinning == Skinning::gpu) return rm.programs_.refusal(rm.model(), pose, method);
  return method_refusal(rm.model(), pose, method);
}

void Renderer::clear(glm::ivec2 origin, glm::ivec2 size, const glm::vec3& colour) {
  if (size.x <= 0 || size.y <= 0) return;
  glScissor(origin.x, origin.y, size.x, size.y);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(colour.r, colour.g, colour.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::begin_frame(const FrameSettings& settings) {
  Impl& m = *impl_;
  if (m.in_frame) m.timer.end();  // the last frame never ended (a draw threw its refusal)
  m.frame = settings;
  m.in_frame = true;
  const glm::ivec2 size = glm::max(settings.size, glm::ivec2(1));
  m.scene = scene_of(settings.camera, size);
  m.timer.begin();

  // The viewport alone: a split view's other half keeps what it has.
  glViewport(settings.origin.x, settings.origin.y, size.x, size.y);
  glScissor(settings.origin.x, settings.origin.y, size.x, size.y);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(settings.background.r, settings.background.g, settings.background.b, 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  if (settings.display.ground) m.ground().draw(settings.ground, m.scene.view_projection, settings.background);
}

void Renderer::draw_model(RenderModel& rm, const Pose& pose, const glm::mat4& placement) {
  draw(rm, pose, nullptr, nullptr, placement);
}

void Renderer::draw_model_deformed(RenderModel& rm, const Pose& pose, std::span<const glm::vec3> positions,
                                   std::span<const glm::vec3> normals, const glm::mat4& placement) {
  if (positions.size() != rm.buffers_.vertex_count() || normals.size() != rm.buffers_.vertex_count())
    throw Error(rm.model_->name + ": " + std::to_string(positions.size()) + " deformed vertices for a mesh of " +
                std::to_string(rm.buffers_.vertex_count()));
  draw(rm, pose, positions.data(), normals.data(), placement);
}

void Renderer::draw_bones(RenderModel& rm, std::span<const glm::vec3> ends, const glm::mat4& placement) {
  Impl& m = *impl_;
  if (!m.in_frame) throw Error("Renderer::draw_bones outside begin_frame/end_frame");
  m.overlay().draw_bones(ends, placement, rm.overlay_vertices_, m.scene.view_projection, m.frame.size);
  glBindVertexArray(0);
}

void Renderer::replace_weights(RenderModel& rm, const SkinWeights& weights) { rm.buffers_.update_weights(weights); }

void Renderer::draw_mesh(const MeshBuffers& mesh, const glm::mat4& placement) {
  Impl& m = *impl_;
  if (!m.in_frame) throw Error("Renderer::draw_mesh outside begin_frame/end_frame");
  set_mesh_uniforms(m.use_static_mesh(), placement, m.scene, colouring_mode::shaded, 0);
  mesh.bind_rest();
  mesh.draw_triangles();
  glBindVertexArray(0);
}

// The model's surface in `pose`, ready to draw: the caller's deformed vertices
// or the CPU's in the deformed buffer with the static program, or the model's
// GPU skinning program with the pose's joints. Times the skinning and upload.
const MeshUniformLocations& Renderer::deform(RenderModel& rm, const Pose& pose, const glm::vec3* deformed_positions,
                                             const glm::vec3* deformed_normals) {
  Impl& m = *impl_;
  const DisplayOptions& d = m.frame.display;
  timings_.cpu_skinning_ms = 0.0;
  const auto upload_start = Clock::now();
  if (deformed_positions == nullptr && d.skinning == Skinning::gpu) {
    const MeshUniformLocations& u = rm.programs_.use(*rm.model_, pose, d.method);
    upload_centres_if_needed(rm.buffers_, rm.centres_, rm.centres_source_, *rm.model_, d.method);
    rm.buffers_.bind_rest();
    timings_.upload_ms = ms_since(upload_start);
    return u;
  }
  const std::size_t n = rm.buffers_.vertex_count();
  if (deformed_positions != nullptr) {
    rm.buffers_.update_deformed({deformed_positions, n}, {deformed_normals, n});
    timings_.upload_ms = ms_since(upload_start);
  } else {
    // Into arrays sized at upload: no allocation. skin() throws the dual quaternion refusal.
    // The centres only for a pose cor can skin: skin() throws the refusal otherwise,
    // before any centres are computed.
    const CentresOfRotation* centres =
        skinning_needs_centres(d.method, pose) ? &held_centres(rm.centres_, rm.centres_source_, *rm.model_) : nullptr;
    skin(*rm.model_, pose, d.method, rm.cpu_positions_, rm.cpu_normals_, nullptr, centres);
    timings_.cpu_skinning_ms = ms_since(upload_start);
    const auto buffer_start = Clock::now();
    rm.buffers_.update_deformed(rm.cpu_positions_, rm.cpu_normals_);
    timings_.upload_ms = ms_since(buffer_start);
  }
  const MeshUniformLocations& u = m.use_static_mesh();
  rm.buffers_.bind_deformed();
  return u;
}

// One draw a material: its colour, tint and texture.
void Renderer::draw_surface(const RenderModel& rm, const MeshUniformLocations& u) {
  const DisplayOptions& d = impl_->frame.display;
  if (d.wireframe) {
    glEnable(GL_POLYGON_OFFSET_FILL);  // push the surface back so its edges show
    glPolygonOffset(1.0f, 1.0f);
  }
  for (const RenderModel::Material& mat : rm.materials_) {
    const bool shown = d.texture && mat.texture >= 0;
    set_material_uniforms(u, {mat.colour, mat.tint},
                          shown ? &rm.textures_[static_cast<std::size_t>(mat.texture)] : nullptr);
    rm.buffers_.draw_triangles(mat.first_index, mat.index_count);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

// The triangle edges, dark over the surface, light alone.
void Renderer::draw_wireframe(const RenderModel& rm, const MeshUniformLocations& u) {
  const AlphaBlend blend;
  set_flat_colour(
      u, impl_->frame.display.mesh ? glm::vec4(0.05f, 0.05f, 0.08f, 0.45f) : glm::vec4(0.85f, 0.87f, 0.9f, 0.9f));
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  rm.buffers_.draw_triangles();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// The rest mesh, unskinned, as a faint see-through shell over the scene.
void Renderer::draw_bind_ghost(const RenderModel& rm, const glm::mat4& placement) {
  Impl& m = *impl_;
  const MeshUniformLocations& u = m.use_static_mesh();
  rm.buffers_.bind_rest();
  set_mesh_uniforms(u, placement, m.scene, colouring_mode::shaded, 0);
  set_flat_colour(u, glm::vec4(0.75f, 0.85f, 1.0f, 0.16f));
  const AlphaBlend blend;
  glDepthMask(GL_FALSE);
  rm.buffers_.draw_triangles();
  glDepthMask(GL_TRUE);
}

void Renderer::draw(RenderModel& rm, const Pose& pose, const glm::vec3* deformed_positions,
                    const glm::vec3* deformed_normals, const glm::mat4& placement) {
  Impl& m = *impl_;
  if (!m.in_frame) throw Error("Renderer::draw_model outside begin_frame/end_frame");
  check_pose(rm, pose);
  const DisplayOptions& d = m.frame.display;
  const MeshUniformLocations& u = deform(rm, pose, deformed_positions, deformed_normals);
  const auto submit_start = Clock::now();
  set_mesh_uniforms(u, placement, m.scene, colouring_of(d), d.heat_joint);
  if (d.mesh) draw_surface(rm, u);
  if (d.wireframe) draw_wireframe(rm, u);
  if (d.bind_ghost) draw_bind_ghost(rm, placement);
  if (d.skeleton || d.joint_axes || d.bind_ghost)
    m.overlay().draw(*rm.model_, pose, placement, d, 0.06f * rm.motion_bounds().diagonal(), rm.overlay_vertices_,
                     m.scene.view_projection, m.frame.size);
  glBindVertexArray(0);
  timings_.submit_ms = ms_since(submit_start);
}

void Renderer::end_frame() {
  Impl& m = *impl_;
  if (!m.in_frame) return;
  m.in_frame = false;
  m.timer.end();
  timings_.gpu_ms = m.timer.last_ms();
  glUseProgram(0);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  check_gl("drawing a frame");
}

void Renderer::skin_on_gpu(RenderModel& rm, const Pose& pose, std::vector<glm::vec3>& positions,
                           std::vector<glm::vec3>& normals, SkinningMethod method) {
  check_pose(rm, pose);
  // The drawing program itself, each vertex once as a point, nothing rasterized.
  const MeshUniformLocations& u = rm.programs_.use(*rm.model_, pose, method);
  upload_centres_if_needed(rm.buffers_, rm.centres_, rm.centres_source_, *rm.model_, method);
  set_mesh_uniforms(u, glm::mat4(1.0f), SceneUniforms{glm::mat4(1.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)},
                    colouring_mode::shaded, 0);
  rm.feedback_.capture(rm.buffers_, positions, normals);
  glUseProgram(0);
  check_gl("transform feedback read-back");
}

}  // namespace skinlab::gpu
