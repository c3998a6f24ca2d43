#pragma once
// Image files through stb: reading and decoding (PNG and JPEG only, recognized by
// their first bytes whatever the file's name), writing PNG, and a model's textures
// decoded for the renderer; writing PNG or JPEG. An image's size is read from its header before it is
// decoded, and one above the pixel budget is refused.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/model/image.hpp"
#include "core/model/model.hpp"
#include "core/model/model_textures.hpp"

namespace skinlab {

inline constexpr int kMaxImageSide = 8192;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{kMaxImageSide} * kMaxImageSide;  // 256 MB as RGBA
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;

// "PNG" or "JPEG" by the first bytes, or null for anything else.
const char* image_kind(const unsigned char* data, std::size_t size);
// An image's size from its header alone (stbi_info), checked against the pixel
// budget before anything is decoded. Throws Error "LABEL: cannot read the NOUN
// (REASON)" or "LABEL: the NOUN is W x H pixels, over the budget of ...".
struct ImageSize {
  int width = 0, height = 0;
};
ImageSize measure_image(const unsigned char* data, std::size_t size, const std::string& label, const char* noun);
// Throws Error naming the file, with a reason, when it cannot be read, is neither
// PNG nor JPEG, is over the pixel budget, or cannot be decoded.
Image read_image_file(const std::string& path);
// An image file's bytes held in memory (an embedded texture), with the same checks;
// throws Error naming `label`.
Image decode_image(const unsigned char* data, std::size_t size, const std::string& label);
// Encodes in memory, then writes through write_file_atomically (atomic_write.hpp):
// on failure throws Error with the system's reason and leaves any existing file or
// directory as it was.
void write_png(const std::string& path, const Image& image);

// The formats an output picture may take, named by the file's extension.
enum class ImageFormat { png, jpeg };
// .png, or .jpg / .jpeg (any case); nothing for another extension.
std::optional<ImageFormat> image_format_for(const std::string& path);
// JPEG at `quality` (1 to 100) through stb's writer, without alpha; written like write_png.
void write_jpeg(const std::string& path, const Image& image, int quality = 92);
void write_image(const std::string& path, const Image& image, ImageFormat format);

// Model::texture_path (a model without submeshes: throws Error when it cannot be
// read), each submesh's texture_path or embedded texture (one that cannot be
// read leaves its mesh untextured, with a line in `warnings`), each decoded once.
ModelTextures load_model_textures(const Model& model);

}  // namespace skinlab
