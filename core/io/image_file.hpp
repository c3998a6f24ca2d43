#pragma once
// Image files through stb: reading and decoding (PNG, JPEG, TGA, BMP, ...),
// writing PNG, and a model's textures decoded for the renderer.
#include <cstddef>
#include <string>

#include "core/model/image.hpp"
#include "core/model/model.hpp"
#include "core/model/model_textures.hpp"

namespace skinlab {

// Throws Error naming the file when it cannot be read or decoded (any format
// stb_image reads).
Image read_image_file(const std::string& path);
// An image file's bytes held in memory (an embedded texture); throws Error
// naming `label` when they cannot be decoded.
Image decode_image(const unsigned char* data, std::size_t size, const std::string& label);
// Writes atomically enough for the CLI: on failure throws Error and removes the file.
void write_png(const std::string& path, const Image& image);

// Model::texture_path (a model without submeshes: throws Error when it cannot be
// read), each submesh's texture_path or embedded texture (one that cannot be
// read leaves its mesh untextured, with a line in `warnings`), each decoded once.
ModelTextures load_model_textures(const Model& model);

}  // namespace skinlab
