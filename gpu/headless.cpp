#include "gpu/headless.hpp"

#include "gpu/context.hpp"
#include "gpu/framebuffer.hpp"

namespace skinlab::gpu {

FrameSettings default_frame_settings(const RenderModel& model, const DisplayOptions& display, glm::ivec2 size) {
  FrameSettings s;
  s.size = size;
  s.display = display;
  s.camera = frame_points(model.framing_points(), static_cast<float>(size.x) / static_cast<float>(size.y));
  s.ground = ground_under(model.motion_bounds());
  return s;
}

void skin_on_gpu_headless(const Model& model, const Pose& pose, std::vector<glm::vec3>& positions,
                          std::vector<glm::vec3>& normals, SkinningMethod method, CentresSource centres) {
  HeadlessRenderer headless;
  // Positions and normals only: no texture is needed.
  RenderModel gpu_model = headless.renderer().upload(model, ModelTextures{}, centres);
  headless.renderer().skin_on_gpu(gpu_model, pose, positions, normals, method);
}

struct HeadlessRenderer::Impl {
  std::unique_ptr<GlContext> context = create_headless_context();
  Renderer renderer;
  Framebuffer target;
};

HeadlessRenderer::HeadlessRenderer() : impl_(std::make_unique<Impl>()) {}
HeadlessRenderer::~HeadlessRenderer() = default;

Renderer& HeadlessRenderer::renderer() { return impl_->renderer; }

void HeadlessRenderer::render(RenderModel& model, const Pose& pose, const FrameSettings& settings, Image& out) {
  render_deformed(model, pose, {}, {}, settings, out);
}

void HeadlessRenderer::render_deformed(RenderModel& model, const Pose& pose, std::span<const glm::vec3> positions,
                                       std::span<const glm::vec3> normals, const FrameSettings& settings, Image& out) {
  Impl& m = *impl_;
  if (m.target.width() != settings.size.x || m.target.height() != settings.size.y)
    m.target = Framebuffer(settings.size.x, settings.size.y, 4);
  m.target.bind();
  m.renderer.begin_frame(settings);
  if (positions.empty()) m.renderer.draw_model(model, pose);
  else m.renderer.draw_model_deformed(model, pose, positions, normals);
  m.renderer.end_frame();
  m.target.read_back(out);
}

}  // namespace skinlab::gpu
