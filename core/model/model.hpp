#pragma once
// A skinned model as loaded: mesh, weights, skeleton with its bind pose, clips.
// The offline side produces it; the runtime side (core/anim/pose.hpp, core/skin/skin.hpp) reads it.
#include <string>
#include <vector>

#include "core/model/clip.hpp"
#include "core/model/mesh.hpp"
#include "core/model/skeleton.hpp"
#include "core/model/skin_weights.hpp"

namespace skinlab {

// The part of an imported model's mesh that came from one mesh of the file (one
// per node instance, in file order), with its material for colour or texture.
struct Submesh {
  std::string name;
  std::uint32_t first_vertex = 0, vertex_count = 0;  // into Mesh::positions
  std::uint32_t first_index = 0, index_count = 0;    // into Mesh::indices
  glm::vec4 base_color{1.0f};                        // the material's diffuse / base colour
  std::string texture_path;                          // its diffuse texture file, empty when none
  int embedded_texture = -1;                         // or its texture inside the file: into Model::embedded_textures
};

// A texture stored inside a model file (a glTF buffer or data URI, an FBX's
// embedded media), as assimp hands it over: an encoded image file's bytes (PNG,
// JPEG, ...) when width is 0, else width x height RGBA texels, rows top first.
struct EmbeddedTexture {
  std::string name;  // as the file names it ("*0", or the embedded file's name)
  std::vector<unsigned char> data;
  int width = 0, height = 0;
};

struct Model {
  std::string name;     // what the user called it: "cylinder", "cat", a path
  Mesh mesh;            // rest (bind-pose) geometry
  SkinWeights weights;  // one row per mesh vertex, normalized
  Skeleton skeleton;
  std::vector<RigidFrame> bind_global;  // B_j
  std::vector<glm::mat4> inverse_bind;  // B_j^-1
  std::vector<Clip> clips;              // the first is the default
  std::string texture_path;             // empty when untextured
  // Joint transforms carry scale (imported models): poses then go through
  // matrices, and Pose::scale holds each joint's local scale.
  bool has_scale = false;
  // Range of the per-vertex weight sums as the file gave them, before normalization.
  float loaded_weight_sum_min = 1.0f;
  float loaded_weight_sum_max = 1.0f;
  // Imported models only (empty otherwise): the file's meshes with their materials,
  // and one line per thing the importer had to adapt (influences beyond six kept
  // out, vertices without weights, bones without a node), for `info` to show.
  std::vector<Submesh> submeshes;
  std::vector<EmbeddedTexture> embedded_textures;  // those the submeshes use
  std::vector<std::string> import_warnings;

  int joint_count() const { return skeleton.joint_count(); }
  // Index of the clip called `name`, or -1.
  int find_clip(const std::string& name) const;
};

// Fills inverse_bind from bind_global.
void compute_inverse_bind(Model& model);

// Why the parts of `model` do not fit together (sizes, parents, joint indices,
// clip joint counts), or nothing.
std::optional<std::string> validate(const Model& model);

}  // namespace skinlab
