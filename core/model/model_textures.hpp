#pragma once
// A model's textures, decoded, for the renderer to upload (gpu's
// Renderer::upload): core/io's load_model_textures makes them from the model's
// files and embedded images, so the GPU layer reads no file.
#include <string>
#include <vector>

#include "core/model/image.hpp"

namespace skinlab {

struct ModelTextures {
  std::vector<Image> images;          // each file or embedded texture decoded once, in order of first use
  int model_image = -1;               // Model::texture_path's (a model without submeshes), or -1
  std::vector<int> submesh_images;    // per Model::submeshes: its texture's image, or -1 (none, or unreadable)
  std::vector<std::string> warnings;  // textures that could not be read, one line each naming the file
};

}  // namespace skinlab
