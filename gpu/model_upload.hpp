#pragma once
// One model's GPU side (RenderModel): its vertex buffers, materials and
// textures, skinning programs, framing (core/analysis/framing.hpp), and the
// scratch arrays the renderer draws it with, all sized at upload so that
// drawing allocates nothing.
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/analysis/framing.hpp"
#include "core/model/model.hpp"
#include "core/model/model_textures.hpp"
#include "core/skin/centres_cache.hpp"
#include "gpu/mesh_buffers.hpp"
#include "gpu/skinning_programs.hpp"
#include "gpu/texture.hpp"
#include "gpu/transform_feedback.hpp"

namespace skinlab::gpu {

// Move-only; made by Renderer::upload, used with the same Renderer, destroyed
// while its context is current.
class RenderModel {
 public:
  // What a material range draws: the mesh uniforms that change from one to the next.
  struct Material {
    std::size_t first_index = 0, index_count = 0;  // into the mesh's indices
    glm::vec3 colour{0.78f, 0.74f, 0.68f};         // untextured (or with textures off)
    glm::vec3 tint{1.0f};                          // what its texture is multiplied by
    int texture = -1;                              // into the model's textures, or none
  };

  RenderModel() = default;
  // Uploads `model` (kept by reference: it must outlive the RenderModel, and not
  // change, for its buffers and its centres of rotation are taken once: an edit means
  // a new upload, as the viewer does) with its decoded `textures` (core/io's
  // load_model_textures; missing entries leave a material untextured) and builds its
  // skinning programs. cor's centres, on their first use, come from `centres`: its
  // cache (which must outlive the RenderModel too) for its sigma, or, when it names
  // no cache, from a cache of the RenderModel's own. Throws Error when the model has
  // no joint or more than max_skinning_joints(dqs).
  RenderModel(const Model& model, const ModelTextures& textures, CentresSource centres = {});
  RenderModel(RenderModel&&) noexcept = default;
  RenderModel& operator=(RenderModel&&) noexcept = default;

  const Model& model() const { return *model_; }
  int joint_count() const { return joint_count_; }
  bool has_texture() const { return !textures_.empty(); }
  // One per mesh of an imported file, with its colour and texture; otherwise one
  // for the whole mesh (the model's texture, else clay).
  const std::vector<Material>& materials() const { return materials_; }
  // Textures that could not be read (the material is then drawn in its colour),
  // one line each naming the file.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Rest-pose bounds, and bounds over (a sample of) every clip: the region the
  // camera frames and the ground sits under, the same for every frame.
  const Bounds& rest_bounds() const { return framing_.rest; }
  const Bounds& motion_bounds() const { return framing_.motion; }
  // A sample of the surface's vertices over those poses, for frame_points().
  const std::vector<glm::vec3>& framing_points() const { return framing_.points; }
  // Whether this model has a GPU program for `method`: dqs always; lbs when the
  // joints fit max_skinning_joints(lbs) (a model between the two limits is drawn
  // by dqs on the GPU, and by lbs on the CPU only).
  bool has_gpu_program(SkinningMethod method) const { return programs_.has(method); }
  // Whether that program has been built yet: on the first draw by `method`.
  bool gpu_program_built(SkinningMethod method) const { return programs_.built(method); }
  // cor's centres once a cor view has drawn this model (CPU or GPU path), else null.
  const CentresOfRotation* held_centres() const { return centres_.get(); }

 private:
  friend class Renderer;
  const Model* model_ = nullptr;
  int joint_count_ = 0;
  Framing framing_;
  MeshBuffers buffers_;
  std::vector<Material> materials_;
  std::vector<Texture2D> textures_;
  std::vector<std::string> warnings_;
  SkinningPrograms programs_;
  // CPU path scratch, sized once at upload.
  std::vector<glm::vec3> cpu_positions_, cpu_normals_;
  std::unique_ptr<CentresCache> own_centres_;  // when the uploader gave no cache
  CentresSource centres_source_;
  std::shared_ptr<const CentresOfRotation> centres_;  // cor's, held from their first use (renderer.cpp)
  FeedbackBuffers feedback_;                          // skin_on_gpu's targets, created on first use
  std::vector<float> overlay_vertices_;               // SkeletonOverlay::floats_for(joint count)
};

}  // namespace skinlab::gpu
