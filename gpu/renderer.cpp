#include "gpu/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/error.hpp"
#include "core/skin/linear_blend_skinning.hpp"
#include "core/skin/skin.hpp"

namespace skinlab::gpu {

namespace {

// GL_MAX_VERTEX_UNIFORM_COMPONENTS minus what mesh.vert's other uniforms take
// (two mat4 and an int, with room to spare for a driver's padding).
constexpr int kReservedUniformComponents = 64;

int components_per_joint(SkinningMethod method) { return method == SkinningMethod::dual_quaternion ? 8 : 16; }

GLint max_vertex_uniform_components() {
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  return components;
}

std::string too_many_joints(const Model& model, SkinningMethod method) {
  const bool dqs = method == SkinningMethod::dual_quaternion;
  std::string message = model.name + ": " + std::to_string(model.joint_count()) +
                        " joints are too many for GPU skinning: the vertex shader's " +
                        (dqs ? "dual quaternion" : "matrix") + " array holds at most " +
                        std::to_string(max_skinning_joints(method)) + " here (GL_MAX_VERTEX_UNIFORM_COMPONENTS = " +
                        std::to_string(max_vertex_uniform_components()) + ", " +
                        std::to_string(components_per_joint(method)) + " per joint)";
  if (!dqs && model.joint_count() <= max_skinning_joints(SkinningMethod::dual_quaternion))
    message += "; --method dqs (8 per joint) or --skinning cpu can draw it";
  return message;
}

// Indices into the tables of mesh uniform locations.
enum MeshUniform { u_placement, u_view_projection, u_heat_joint, u_colouring, u_textured, u_texture, u_flat_colour,
                   u_eye, u_light_direction, u_base_colour, u_texture_tint, kMeshUniformCount };
constexpr const char* kMeshUniformNames[kMeshUniformCount] = {
    "u_placement", "u_view_projection", "u_heat_joint",      "u_colouring",   "u_textured",    "u_texture",
    "u_flat_colour", "u_eye",           "u_light_direction", "u_base_colour", "u_texture_tint"};
static_assert(kMeshUniformCount <= RenderModel::kMeshUniformSlots);

void locate_mesh_uniforms(const ShaderProgram& program, GLint* out) {
  for (int i = 0; i < kMeshUniformCount; ++i) out[i] = program.uniform(kMeshUniformNames[i]);
}

// Overlay vertex: position xyz, colour rgba.
constexpr int kOverlayFloats = 7;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

ProgramDesc mesh_program_desc(const char* skinning_define, int max_joints) {
  ProgramDesc d;
  d.stages = {{GL_VERTEX_SHADER, &shader_source("mesh.vert")}, {GL_FRAGMENT_SHADER, &shader_source("mesh.frag")}};
  if (skinning_define != nullptr) {
    d.defines = {skinning_define, "MAX_JOINTS " + std::to_string(max_joints)};
    d.feedback_varyings = {"tf_position", "tf_normal"};
  }
  return d;
}

void grow(Bounds& b, const glm::vec3& p) {
  b.min = glm::min(b.min, p);
  b.max = glm::max(b.max, p);
}

void grow(Bounds& b, const std::vector<glm::vec3>& points) {
  for (const glm::vec3& p : points) grow(b, p);
}

float round_cell(float size) {
  // 1, 2 or 5 times a power of ten, near a tenth of the size.
  const float target = std::max(size * 0.1f, 1e-3f);
  const float p = std::pow(10.0f, std::floor(std::log10(target)));
  for (const float m : {1.0f, 2.0f, 5.0f})
    if (m * p >= target) return m * p;
  return 10.0f * p;
}

}  // namespace

int max_skinning_joints(SkinningMethod method) {
  return std::max(0, (max_vertex_uniform_components() - kReservedUniformComponents) / components_per_joint(method));
}

std::array<FrameSettings, 2> split_view(const FrameSettings& whole) {
  std::array<FrameSettings, 2> halves{whole, whole};
  const int left = whole.size.x / 2;
  halves[0].size.x = std::max(left, 1);
  halves[0].display.method = SkinningMethod::linear_blend;
  halves[1].origin.x = whole.origin.x + left;
  halves[1].size.x = std::max(whole.size.x - left, 1);
  halves[1].display.method = SkinningMethod::dual_quaternion;
  return halves;
}

Ground ground_under(const Bounds& bounds) {
  Ground g;
  const float size = std::max(bounds.diagonal(), 1e-3f);
  g.height = bounds.min.y - 0.02f * size;
  g.center = {bounds.center().x, bounds.center().z};
  g.half_size = 1.5f * size;
  g.cell = round_cell(size);
  return g;
}

// ---------------------------------------------------------------- RenderModel

RenderModel::RenderModel(RenderModel&& o) noexcept { *this = std::move(o); }

RenderModel& RenderModel::operator=(RenderModel&& o) noexcept {
  if (this != &o) {
    release_feedback();
    model_ = std::exchange(o.model_, nullptr);
    joint_count_ = o.joint_count_;
    rest_bounds_ = o.rest_bounds_;
    motion_bounds_ = o.motion_bounds_;
    framing_points_ = std::move(o.framing_points_);
    buffers_ = std::move(o.buffers_);
    materials_ = std::move(o.materials_);
    textures_ = std::move(o.textures_);
    warnings_ = std::move(o.warnings_);
    skinned_ = std::move(o.skinned_);
    skinned_matrices_ = o.skinned_matrices_;
    std::copy(std::begin(o.skinned_uniforms_), std::end(o.skinned_uniforms_), std::begin(skinned_uniforms_));
    lbs_too_many_joints_ = std::move(o.lbs_too_many_joints_);
    dual_quaternion_ = std::move(o.dual_quaternion_);
    dual_quaternion_array_ = o.dual_quaternion_array_;
    std::copy(std::begin(o.dual_quaternion_uniforms_), std::end(o.dual_quaternion_uniforms_),
              std::begin(dual_quaternion_uniforms_));
    dual_quaternions_ = std::move(o.dual_quaternions_);
    bind_pose_ = std::move(o.bind_pose_);
    cpu_positions_ = std::move(o.cpu_positions_);
    cpu_normals_ = std::move(o.cpu_normals_);
    feedback_buffers_[0] = std::exchange(o.feedback_buffers_[0], 0);
    feedback_buffers_[1] = std::exchange(o.feedback_buffers_[1], 0);
    overlay_vertices_ = std::move(o.overlay_vertices_);
  }
  return *this;
}

RenderModel::~RenderModel() { release_feedback(); }

bool RenderModel::has_gpu_program(SkinningMethod method) const {
  return method == SkinningMethod::dual_quaternion ? dual_quaternion_.valid() : skinned_.valid();
}

void RenderModel::release_feedback() {
  if (feedback_buffers_[0] != 0) glDeleteBuffers(2, feedback_buffers_);
  feedback_buffers_[0] = feedback_buffers_[1] = 0;
}

// ---------------------------------------------------------------- Renderer

struct Renderer::Impl {
  ShaderProgram static_mesh;  // mesh.vert without skinning: the CPU path and the bind ghost
  GLint static_uniforms[kMeshUniformCount] = {};
  ShaderProgram ground;
  GLint ground_view_projection = -1, ground_height = -1, ground_center = -1, ground_half_size = -1,
        ground_cell = -1, ground_background = -1;
  ShaderProgram lines;   // overlay.vert + overlay_line.geom + overlay_line.frag
  GLint lines_view_projection = -1, lines_viewport = -1, lines_width = -1;
  ShaderProgram points;  // overlay.vert + overlay_point.frag
  GLint points_view_projection = -1, points_size = -1;

  GLuint empty_vao = 0;  // the ground's vertices come from gl_VertexID
  GLuint overlay_vao = 0, overlay_vbo = 0;
  std::size_t overlay_capacity = 0;  // floats; grows only for a larger model

  GLuint time_queries[2] = {0, 0};
  bool query_issued[2] = {false, false};
  int query_index = 0;
  double last_gpu_ms = -1.0;

  FrameSettings frame;
  glm::mat4 view_projection{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 light_direction{0.0f, 1.0f, 0.0f};
  bool in_frame = false;
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.static_mesh = ShaderProgram(mesh_program_desc(nullptr, 0));
  locate_mesh_uniforms(m.static_mesh, m.static_uniforms);

  ProgramDesc ground;
  ground.stages = {{GL_VERTEX_SHADER, &shader_source("ground.vert")},
                   {GL_FRAGMENT_SHADER, &shader_source("ground.frag")}};
  m.ground = ShaderProgram(ground);
  m.ground_view_projection = m.ground.uniform("u_view_projection");
  m.ground_height = m.ground.uniform("u_height");
  m.ground_center = m.ground.uniform("u_center");
  m.ground_half_size = m.ground.uniform("u_half_size");
  m.ground_cell = m.ground.uniform("u_cell");
  m.ground_background = m.ground.uniform("u_background");

  ProgramDesc lines;
  lines.stages = {{GL_VERTEX_SHADER, &shader_source("overlay.vert")},
                  {GL_GEOMETRY_SHADER, &shader_source("overlay_line.geom")},
                  {GL_FRAGMENT_SHADER, &shader_source("overlay_line.frag")}};
  m.lines = ShaderProgram(lines);
  m.lines_view_projection = m.lines.uniform("u_view_projection");
  m.lines_viewport = m.lines.uniform("u_viewport_size");
  m.lines_width = m.lines.uniform("u_line_width");

  ProgramDesc points;
  points.stages = {{GL_VERTEX_SHADER, &shader_source("overlay.vert")},
                   {GL_FRAGMENT_SHADER, &shader_source("overlay_point.frag")}};
  m.points = ShaderProgram(points);
  m.points_view_projection = m.points.uniform("u_view_projection");
  m.points_size = m.points.uniform("u_point_size");

  glGenVertexArrays(1, &m.empty_vao);
  glGenVertexArrays(1, &m.overlay_vao);
  glGenBuffers(1, &m.overlay_vbo);
  glBindVertexArray(m.overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kOverlayFloats * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kOverlayFloats * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glGenQueries(2, m.time_queries);
  check_gl("renderer set-up");
}

Renderer::~Renderer() {
  Impl& m = *impl_;
  glDeleteVertexArrays(1, &m.empty_vao);
  glDeleteVertexArrays(1, &m.overlay_vao);
  glDeleteBuffers(1, &m.overlay_vbo);
  glDeleteQueries(2, m.time_queries);
}

RenderModel Renderer::upload(const Model& model) {
  const int joints = model.joint_count();
  // The dual quaternion array is the smaller: beyond its limit no GPU program fits.
  if (joints > max_skinning_joints(SkinningMethod::dual_quaternion)) throw Error(too_many_joints(model, SkinningMethod::dual_quaternion));
  if (joints < 1) throw Error(model.name + ": a model needs at least one joint to be drawn");

  RenderModel r;
  r.model_ = &model;
  r.joint_count_ = joints;
  r.buffers_ = MeshBuffers(model.mesh, model.weights);
  // Materials: the file's meshes in order (their textures read once each, an
  // unreadable one tried once), else the whole mesh with the model's texture.
  std::vector<std::pair<std::string, int>> read;  // path, index into textures_ or -1
  auto texture_index = [&](const std::string& path) {
    for (const auto& [p, index] : read)
      if (p == path) return index;
    read.emplace_back(path, -1);
    r.textures_.push_back(load_texture_png(path));
    return read.back().second = static_cast<int>(r.textures_.size() - 1);
  };
  // Each embedded texture's index into textures_, -1 once it failed, -2 before it is tried.
  std::vector<int> embedded_read(model.embedded_textures.size(), -2);
  auto embedded_index = [&](int embedded) {
    int& index = embedded_read[static_cast<std::size_t>(embedded)];
    if (index != -2) return index;
    index = -1;
    const EmbeddedTexture& e = model.embedded_textures[static_cast<std::size_t>(embedded)];
    const std::string label = model.name + ": embedded texture " + e.name;
    Image image;
    if (e.width > 0) {
      if (e.data.size() != static_cast<std::size_t>(e.width) * static_cast<std::size_t>(e.height) * 4)
        throw Error(label + ": " + std::to_string(e.data.size()) + " bytes for " + std::to_string(e.width) + " x " +
                    std::to_string(e.height) + " texels");
      image.width = e.width;
      image.height = e.height;
      image.rgba = e.data;
    } else {
      image = decode_image(e.data.data(), e.data.size(), label);
    }
    r.textures_.emplace_back(image);
    return index = static_cast<int>(r.textures_.size() - 1);
  };
  if (model.submeshes.empty()) {
    RenderModel::Material whole;
    whole.index_count = model.mesh.indices.size();
    if (!model.texture_path.empty()) whole.texture = texture_index(model.texture_path);
    r.materials_.push_back(whole);
  }
  for (const Submesh& sub : model.submeshes) {
    RenderModel::Material mat;
    mat.first_index = sub.first_index;
    mat.index_count = sub.index_count;
    mat.colour = mat.tint = glm::vec3(sub.base_color);
    if (!sub.texture_path.empty() || sub.embedded_texture >= 0) {
      try {
        mat.texture = sub.embedded_texture >= 0 ? embedded_index(sub.embedded_texture) : texture_index(sub.texture_path);
      } catch (const Error& e) {
        r.warnings_.push_back(std::string(e.what()) + "; mesh '" + sub.name + "' (and any other using it) drawn in its material colour");
      }
    }
    r.materials_.push_back(mat);
  }
  if (joints <= max_skinning_joints(SkinningMethod::linear_blend)) {
    r.skinned_ = ShaderProgram(mesh_program_desc("SKINNING_LBS", joints));
    r.skinned_matrices_ = r.skinned_.uniform("u_skinning[0]");
    locate_mesh_uniforms(r.skinned_, r.skinned_uniforms_);
    if (r.skinned_matrices_ < 0) throw Error(r.skinned_.label() + ": no u_skinning uniform");
  } else {
    r.lbs_too_many_joints_ = too_many_joints(model, SkinningMethod::linear_blend);
  }
  r.dual_quaternion_ = ShaderProgram(mesh_program_desc("SKINNING_DQS", joints));
  r.dual_quaternion_array_ = r.dual_quaternion_.uniform("u_dual_quaternions[0]");
  locate_mesh_uniforms(r.dual_quaternion_, r.dual_quaternion_uniforms_);
  if (r.dual_quaternion_array_ < 0) throw Error(r.dual_quaternion_.label() + ": no u_dual_quaternions uniform");
  r.dual_quaternions_.resize(static_cast<std::size_t>(joints));

  r.cpu_positions_.resize(model.mesh.vertex_count());
  r.cpu_normals_.resize(model.mesh.vertex_count());
  evaluate_bind_pose(model, r.bind_pose_);

  // Bones, axes and joints of the animated and the bind skeleton.
  const auto j = static_cast<std::size_t>(joints);
  r.overlay_vertices_.resize(2 * (2 * j + 6 * j + j) * kOverlayFloats);

  r.rest_bounds_ = compute_bounds(model.mesh.positions);
  r.motion_bounds_ = r.rest_bounds_;
  // Every vertex when few, else a spread-out sample, from each sampled pose.
  const std::size_t stride = std::max<std::size_t>(1, model.mesh.vertex_count() / 1500);
  auto keep_for_framing = [&](const std::vector<glm::vec3>& points) {
    for (std::size_t v = 0; v < points.size(); v += stride) r.framing_points_.push_back(points[v]);
  };
  keep_for_framing(model.mesh.positions);
  // The skeleton is drawn too (and is all there is to see of a motion capture):
  // its joints count, at rest and in each sampled pose.
  auto keep_joints = [&](const std::vector<RigidFrame>& frames) {
    for (const RigidFrame& f : frames) {
      r.framing_points_.push_back(f.translation);
      grow(r.motion_bounds_, f.translation);
    }
  };
  keep_joints(model.bind_global);
  // A sample of every clip, enough to keep the camera and ground still over all of them.
  Pose pose;
  for (std::size_t clip = 0; clip < model.clips.size(); ++clip) {
    const int keys = model.clips[clip].key_count();
    const int samples = std::min(24, 4 * (keys - 1));
    for (int s = 0; s <= samples && keys > 1; ++s) {
      evaluate_pose(model, static_cast<int>(clip), static_cast<double>(keys - 1) * s / samples, ClipEnd::clamp, pose);
      skin_linear_blend(model, pose, r.cpu_positions_, r.cpu_normals_);
      grow(r.motion_bounds_, r.cpu_positions_);
      keep_for_framing(r.cpu_positions_);
      keep_joints(pose.global);
    }
  }
  check_gl("model upload");
  return r;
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
  if (m.in_frame) {
    // The last frame never ended (a draw threw its refusal): close its time query.
    glEndQuery(GL_TIME_ELAPSED);
    m.query_issued[m.query_index] = true;
    m.query_index = 1 - m.query_index;
  }
  m.frame = settings;
  m.in_frame = true;
  const glm::ivec2 size = glm::max(settings.size, glm::ivec2(1));
  const glm::mat4 view = view_matrix(settings.camera);
  m.view_projection = projection_matrix(settings.camera, static_cast<float>(size.x) / static_cast<float>(size.y)) * view;
  m.eye = eye_position(settings.camera);
  // A key light above and to the left of the viewer, fixed to the camera.
  const glm::mat3 camera_to_world = glm::transpose(glm::mat3(view));
  m.light_direction = glm::normalize(camera_to_world * glm::vec3(-0.45f, 0.75f, 0.55f));

  if (m.query_issued[m.query_index]) {
    GLint available = 0;
    glGetQueryObjectiv(m.time_queries[m.query_index], GL_QUERY_RESULT_AVAILABLE, &available);
    if (available) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(m.time_queries[m.query_index], GL_QUERY_RESULT, &ns);
      m.last_gpu_ms = static_cast<double>(ns) * 1e-6;
    }
    m.query_issued[m.query_index] = false;
  }
  glBeginQuery(GL_TIME_ELAPSED, m.time_queries[m.query_index]);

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

  if (settings.display.ground) {
    const Ground& g = settings.ground;
    m.ground.use();
    glUniformMatrix4fv(m.ground_view_projection, 1, GL_FALSE, glm::value_ptr(m.view_projection));
    glUniform1f(m.ground_height, g.height);
    glUniform2f(m.ground_center, g.center.x, g.center.y);
    glUniform1f(m.ground_half_size, g.half_size);
    glUniform1f(m.ground_cell, g.cell);
    glUniform3f(m.ground_background, settings.background.r, settings.background.g, settings.background.b);
    glBindVertexArray(m.empty_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
}

namespace {

// What one material range draws with; `texture` (bound to unit 0) when it is shown, else null.
void set_material_uniforms(const GLint* u, const RenderModel::Material& material, const Texture2D* texture) {
  if (texture != nullptr) texture->bind(0);
  glUniform1i(u[u_textured], texture != nullptr ? 1 : 0);
  glUniform3fv(u[u_base_colour], 1, glm::value_ptr(material.colour));
  glUniform3fv(u[u_texture_tint], 1, glm::value_ptr(material.tint));
}

// Everything but the material, which is left untextured clay (set_material_uniforms changes it).
void set_mesh_uniforms(const GLint* u, const glm::mat4& placement, const glm::mat4& view_projection,
                       const glm::vec3& eye, const glm::vec3& light, int colouring, int heat_joint) {
  glUniformMatrix4fv(u[u_placement], 1, GL_FALSE, glm::value_ptr(placement));
  glUniformMatrix4fv(u[u_view_projection], 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(u[u_eye], 1, glm::value_ptr(eye));
  glUniform3fv(u[u_light_direction], 1, glm::value_ptr(light));
  glUniform1i(u[u_colouring], colouring);
  glUniform1i(u[u_heat_joint], heat_joint);
  glUniform1i(u[u_texture], 0);
  set_material_uniforms(u, RenderModel::Material{}, nullptr);
}

void flat(const GLint* u, const glm::vec4& colour) {
  glUniform1i(u[u_colouring], 3);
  glUniform4fv(u[u_flat_colour], 1, glm::value_ptr(colour));
}

float* put_vertex(float* out, const glm::vec3& p, const glm::vec4& c) {
  out[0] = p.x, out[1] = p.y, out[2] = p.z;
  out[3] = c.r, out[4] = c.g, out[5] = c.b, out[6] = c.a;
  return out + kOverlayFloats;
}

}  // namespace

std::optional<std::string> Renderer::skinning_refusal(const RenderModel& rm, const Pose& pose, Skinning skinning,
                                                      SkinningMethod method) {
  if (method == SkinningMethod::dual_quaternion) return dual_quaternion_refusal(*rm.model_, pose);
  if (skinning == Skinning::gpu && !rm.skinned_.valid()) return rm.lbs_too_many_joints_;
  return std::nullopt;
}

// The model's GPU program for `method`, in use, with the pose's joints uploaded
// (straight from the pose's matrices, or from the dual quaternions computed into
// the RenderModel's own array: nothing allocated). The mesh uniforms' locations.
const GLint* Renderer::use_gpu_skinning(RenderModel& rm, const Pose& pose, SkinningMethod method) {
  if (auto why = skinning_refusal(rm, pose, Skinning::gpu, method)) throw Error(*why);
  if (method == SkinningMethod::dual_quaternion) {
    const std::span<const DualQuaternion> palette = dual_quaternion_palette(*rm.model_, pose);  // the pose's own
    rm.dual_quaternion_.use();
    // Two vec4 per joint, real then dual, each x, y, z, w (core/math/dual_quaternion.hpp).
    glUniform4fv(rm.dual_quaternion_array_, 2 * rm.joint_count_, &palette[0].real.x);
    return rm.dual_quaternion_uniforms_;
  }
  rm.skinned_.use();
  glUniformMatrix4fv(rm.skinned_matrices_, rm.joint_count_, GL_FALSE, glm::value_ptr(pose.skinning[0]));
  return rm.skinned_uniforms_;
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

void Renderer::draw(RenderModel& rm, const Pose& pose, const glm::vec3* deformed_positions,
                    const glm::vec3* deformed_normals, const glm::mat4& placement) {
  Impl& m = *impl_;
  if (!m.in_frame) throw Error("Renderer::draw_model outside begin_frame/end_frame");
  const Model& model = *rm.model_;
  if (pose.skinning.size() != static_cast<std::size_t>(rm.joint_count_) ||
      pose.global.size() != static_cast<std::size_t>(rm.joint_count_))
    throw Error(model.name + ": the pose has " + std::to_string(pose.skinning.size()) + " joints, the model " +
                std::to_string(rm.joint_count_));
  const DisplayOptions& d = m.frame.display;
  timings_.cpu_skinning_ms = 0.0;

  const int colouring = d.colouring == Colouring::weights ? 1 : d.colouring == Colouring::heatmap ? 2 : 0;

  const GLint* u = nullptr;
  const auto upload_start = Clock::now();
  if (deformed_positions != nullptr) {
    const std::size_t n = rm.buffers_.vertex_count();
    rm.buffers_.update_deformed({deformed_positions, n}, {deformed_normals, n});
    timings_.upload_ms = ms_since(upload_start);
    m.static_mesh.use();
    rm.buffers_.bind_deformed();
    u = m.static_uniforms;
  } else if (d.skinning == Skinning::gpu) {
    u = use_gpu_skinning(rm, pose, d.method);
    rm.buffers_.bind_rest();
    timings_.upload_ms = ms_since(upload_start);
  } else {
    // Sized at upload: no allocation. skin() throws the dual quaternion refusal.
    skin(model, pose, d.method, rm.cpu_positions_, rm.cpu_normals_);
    timings_.cpu_skinning_ms = ms_since(upload_start);
    const auto buffer_start = Clock::now();
    rm.buffers_.update_deformed(rm.cpu_positions_, rm.cpu_normals_);
    timings_.upload_ms = ms_since(buffer_start);
    m.static_mesh.use();
    rm.buffers_.bind_deformed();
    u = m.static_uniforms;
  }
  const auto submit_start = Clock::now();
  set_mesh_uniforms(u, placement, m.view_projection, m.eye, m.light_direction, colouring, d.heat_joint);

  if (d.mesh) {
    if (d.wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);  // push the surface back so its edges show
      glPolygonOffset(1.0f, 1.0f);
    }
    // One draw a material: its colour, tint and texture.
    for (const RenderModel::Material& mat : rm.materials_) {
      const bool shown = d.texture && mat.texture >= 0;
      set_material_uniforms(u, mat, shown ? &rm.textures_[static_cast<std::size_t>(mat.texture)] : nullptr);
      rm.buffers_.draw_triangles(mat.first_index, mat.index_count);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  if (d.wireframe) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    flat(u, d.mesh ? glm::vec4(0.05f, 0.05f, 0.08f, 0.45f) : glm::vec4(0.85f, 0.87f, 0.9f, 0.9f));
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    rm.buffers_.draw_triangles();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_BLEND);
  }
  if (d.bind_ghost) {
    // The rest mesh, unskinned, as a faint see-through shell over the scene.
    m.static_mesh.use();
    rm.buffers_.bind_rest();
    set_mesh_uniforms(m.static_uniforms, placement, m.view_projection, m.eye, m.light_direction, 0, 0);
    flat(m.static_uniforms, glm::vec4(0.75f, 0.85f, 1.0f, 0.16f));
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    rm.buffers_.draw_triangles();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  if (d.skeleton || d.joint_axes || d.bind_ghost) {
    // Overlay vertices: line pairs first (bind bones, bones, axes), then joint points.
    const std::vector<int>& parents = model.skeleton.parents;
    const float axis_length = 0.06f * rm.motion_bounds_.diagonal();
    float* out = rm.overlay_vertices_.data();
    auto world = [&](const RigidFrame& f) { return glm::vec3(placement * glm::vec4(f.translation, 1.0f)); };
    if (d.bind_ghost)
      for (std::size_t j = 0; j < parents.size(); ++j)
        if (parents[j] >= 0) {
          const glm::vec4 grey(0.62f, 0.66f, 0.74f, 1.0f);
          out = put_vertex(out, world(model.bind_global[static_cast<std::size_t>(parents[j])]), grey);
          out = put_vertex(out, world(model.bind_global[j]), grey);
        }
    if (d.skeleton)
      for (std::size_t j = 0; j < parents.size(); ++j)
        if (parents[j] >= 0) {
          const glm::vec4 bone(1.0f, 0.86f, 0.32f, 1.0f);
          out = put_vertex(out, world(pose.global[static_cast<std::size_t>(parents[j])]), bone);
          out = put_vertex(out, world(pose.global[j]), bone);
        }
    if (d.joint_axes)
      for (std::size_t j = 0; j < parents.size(); ++j) {
        const glm::vec3 origin = world(pose.global[j]);
        for (int a = 0; a < 3; ++a) {
          glm::vec3 axis(0.0f);
          axis[a] = axis_length;
          glm::vec4 colour(0.15f, 0.15f, 0.15f, 1.0f);
          colour[a] = 0.95f;
          const glm::vec3 tip = glm::vec3(placement * glm::vec4(transform_point(pose.global[j], axis), 1.0f));
          out = put_vertex(out, origin, colour);
          out = put_vertex(out, tip, colour);
        }
      }
    const auto line_floats = static_cast<std::size_t>(out - rm.overlay_vertices_.data());
    if (d.skeleton || d.bind_ghost)
      for (std::size_t j = 0; j < parents.size(); ++j) {
        if (d.bind_ghost) out = put_vertex(out, world(model.bind_global[j]), glm::vec4(0.62f, 0.66f, 0.74f, 1.0f));
        if (d.skeleton)
          out = put_vertex(out, world(pose.global[j]),
                           parents[j] < 0 ? glm::vec4(1.0f, 0.45f, 0.3f, 1.0f) : glm::vec4(0.97f, 0.97f, 0.97f, 1.0f));
      }
    const auto total_floats = static_cast<std::size_t>(out - rm.overlay_vertices_.data());

    glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
    if (total_floats > m.overlay_capacity) {
      m.overlay_capacity = rm.overlay_vertices_.size();
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.overlay_capacity * sizeof(float)), nullptr,
                   GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(total_floats * sizeof(float)),
                    rm.overlay_vertices_.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    // Over the mesh: no depth test.
    const float scale = std::max(1.0f, static_cast<float>(m.frame.size.y) / 600.0f);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(m.overlay_vao);
    if (line_floats > 0) {
      m.lines.use();
      glUniformMatrix4fv(m.lines_view_projection, 1, GL_FALSE, glm::value_ptr(m.view_projection));
      glUniform2f(m.lines_viewport, static_cast<float>(std::max(m.frame.size.x, 1)),
                  static_cast<float>(std::max(m.frame.size.y, 1)));
      glUniform1f(m.lines_width, 2.5f * scale);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_floats / kOverlayFloats));
    }
    if (total_floats > line_floats) {
      m.points.use();
      glEnable(GL_PROGRAM_POINT_SIZE);
      glUniformMatrix4fv(m.points_view_projection, 1, GL_FALSE, glm::value_ptr(m.view_projection));
      glUniform1f(m.points_size, 9.0f * scale);
      glDrawArrays(GL_POINTS, static_cast<GLint>(line_floats / kOverlayFloats),
                   static_cast<GLsizei>((total_floats - line_floats) / kOverlayFloats));
      glDisable(GL_PROGRAM_POINT_SIZE);
    }
    glEnable(GL_DEPTH_TEST);
  }
  glBindVertexArray(0);
  timings_.submit_ms = ms_since(submit_start);
}

void Renderer::end_frame() {
  Impl& m = *impl_;
  if (!m.in_frame) return;
  m.in_frame = false;
  glEndQuery(GL_TIME_ELAPSED);
  m.query_issued[m.query_index] = true;
  m.query_index = 1 - m.query_index;
  timings_.gpu_ms = m.last_gpu_ms;
  glUseProgram(0);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  check_gl("drawing a frame");
}

void Renderer::skin_on_gpu(RenderModel& rm, const Pose& pose, std::vector<glm::vec3>& positions,
                           std::vector<glm::vec3>& normals, SkinningMethod method) {
  const std::size_t n = rm.buffers_.vertex_count();
  if (pose.skinning.size() != static_cast<std::size_t>(rm.joint_count_) ||
      pose.global.size() != static_cast<std::size_t>(rm.joint_count_))
    throw Error(rm.model_->name + ": the pose has " + std::to_string(pose.skinning.size()) + " joints, the model " +
                std::to_string(rm.joint_count_));
  const auto bytes = static_cast<GLsizeiptr>(n * sizeof(glm::vec3));
  if (rm.feedback_buffers_[0] == 0) {
    glGenBuffers(2, rm.feedback_buffers_);
    for (GLuint i = 0; i < 2; ++i) {
      glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, rm.feedback_buffers_[i]);
      glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    }
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  }
  // The drawing program itself, each vertex once as a point, nothing rasterized.
  const GLint* u = use_gpu_skinning(rm, pose, method);
  set_mesh_uniforms(u, glm::mat4(1.0f), glm::mat4(1.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 0, 0);
  rm.buffers_.bind_rest();
  glEnable(GL_RASTERIZER_DISCARD);
  // GL 3.3 has only the default transform feedback object: bind its targets each time.
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, rm.feedback_buffers_[0]);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 1, rm.feedback_buffers_[1]);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 1, 0);
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);

  positions.resize(n);
  normals.resize(n);
  glBindBuffer(GL_COPY_READ_BUFFER, rm.feedback_buffers_[0]);
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, bytes, positions.data());
  glBindBuffer(GL_COPY_READ_BUFFER, rm.feedback_buffers_[1]);
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, bytes, normals.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  glUseProgram(0);
  check_gl("transform feedback read-back");
}

}  // namespace skinlab::gpu
