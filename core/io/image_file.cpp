#include "core/io/image_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/error.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/read_file.hpp"

namespace skinlab {

namespace {

// stb's failure reason, or `fallback` when it gives none. Printable ASCII only: stb
// quotes bytes of the file in some (an unknown PNG chunk's type, newlines included),
// and an error is one line.
std::string stb_reason(const char* fallback) {
  const char* why = stbi_failure_reason();
  std::string reason = why && *why ? why : fallback;
  for (char& c : reason)
    if (c < 0x20 || c > 0x7e) c = '?';
  return reason;
}

// stb's decoded pixels (or null, for its failure reason) into an Image.
Image take_stb_pixels(unsigned char* data, int w, int h, const std::string& label) {
  if (data == nullptr) {
    throw Error(label + ": cannot read the image (" + stb_reason("the decoder gave no reason") + ")");
  }
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return image;
}

Image embedded_image(const Model& model, const EmbeddedTexture& e) {
  const std::string label = model.name + ": embedded texture " + e.name;
  if (e.width <= 0) return decode_image(e.data.data(), e.data.size(), label);
  if (static_cast<std::uint64_t>(e.width) * static_cast<std::uint64_t>(e.height) > kMaxImagePixels)
    throw Error(label + ": the image is " + std::to_string(e.width) + " x " + std::to_string(e.height) +
                " pixels, over the budget of " + std::to_string(kMaxImageSide) + " x " + std::to_string(kMaxImageSide));
  if (e.data.size() != static_cast<std::size_t>(e.width) * static_cast<std::size_t>(e.height) * 4)
    throw Error(label + ": " + std::to_string(e.data.size()) + " bytes for " + std::to_string(e.width) + " x " +
                std::to_string(e.height) + " texels");
  Image image;
  image.width = e.width;
  image.height = e.height;
  image.rgba = e.data;
  return image;
}

// Decodes each texture once, on first use; one that failed stays -1 (tried once).
class TextureReader {
 public:
  TextureReader(const Model& model, ModelTextures& out)
      : model_(model), out_(out), embedded_(model.embedded_textures.size(), -2) {}

  int file(const std::string& path) {
    for (const auto& [p, index] : files_)
      if (p == path) return index;
    files_.emplace_back(path, -1);
    out_.images.push_back(read_image_file(path));
    return files_.back().second = static_cast<int>(out_.images.size() - 1);
  }

  int embedded(int which) {
    int& index = embedded_[static_cast<std::size_t>(which)];
    if (index != -2) return index;
    index = -1;
    out_.images.push_back(embedded_image(model_, model_.embedded_textures[static_cast<std::size_t>(which)]));
    return index = static_cast<int>(out_.images.size() - 1);
  }

 private:
  const Model& model_;
  ModelTextures& out_;
  std::vector<std::pair<std::string, int>> files_;  // path, index into images or -1
  std::vector<int> embedded_;                       // index into images, -1 once it failed, -2 before it is tried
};

}  // namespace

Image read_image_file(const std::string& path) {
  const std::string bytes = read_file(path, "image", kMaxImageFileBytes);
  return decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path);
}

const char* image_kind(const unsigned char* data, std::size_t size) {
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= sizeof png && std::memcmp(data, png, sizeof png) == 0) return "PNG";
  if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff) return "JPEG";
  return nullptr;
}

namespace {

// A whole PNG file's chunks each within it (stb reserves what a chunk's length says before
// it reads the chunk: an 87-byte file declaring a 1.2 GB IDAT had it allocate 2 GB),
// up to IEND or the end of the bytes. Throws Error naming `label`.
void check_png_chunks(const unsigned char* data, std::size_t size, const std::string& label, const char* noun) {
  std::size_t at = 8;  // after the signature
  while (size - at >= 8) {
    const std::uint32_t length = std::uint32_t{data[at]} << 24 | std::uint32_t{data[at + 1]} << 16 |
                                 std::uint32_t{data[at + 2]} << 8 | std::uint32_t{data[at + 3]};
    const bool end = std::memcmp(data + at + 4, "IEND", 4) == 0;
    if (length > size - at - 8)
      throw Error(label + ": cannot read the " + noun + " (a PNG chunk of " + std::to_string(length) +
                  " bytes runs past the file's end at byte " + std::to_string(size) + ")");
    if (end) return;
    at += 8 + std::size_t{length} + std::min<std::size_t>(4, size - at - 8 - length);  // its CRC, when there
  }
}

// A JPEG's Huffman tables (DHT segments) each of at most 256 codes, in the bytes given
// (a header's first bytes, or the whole file): stb's table holds 257 code sizes and
// Debian's stb writes past it for larger counts (found by tests/fuzz/texture). Walks
// the markers from SOI, through entropy-coded data (0xFF 0x00 and RSTn are not
// markers) to EOI or the end of the bytes. Throws Error naming `label`.
void check_jpeg_huffman_tables(const unsigned char* data, std::size_t size, const std::string& label,
                               const char* noun) {
  std::size_t at = 2;  // after SOI
  while (at + 4 <= size) {
    if (data[at] != 0xff || data[at + 1] == 0x00 || (data[at + 1] >= 0xd0 && data[at + 1] <= 0xd7) ||
        data[at + 1] == 0xff) {
      ++at;  // entropy-coded data, stuffing, a restart or fill byte
      continue;
    }
    const unsigned char marker = data[at + 1];
    if (marker == 0xd9) return;  // EOI
    const std::size_t length = std::size_t{data[at + 2]} << 8 | data[at + 3];
    const std::size_t end = std::min(size, at + 2 + length);
    if (marker == 0xc4) {
      for (std::size_t t = at + 4; t < end;) {  // tables: class/id, 16 counts, the values
        // stb reads a table's 16 counts whole, past the segment's length when it ends
        // inside them (found by tests/fuzz/texture): so are they counted here.
        std::size_t codes = 0;
        for (std::size_t i = t + 1; i < std::min(size, t + 17); ++i) codes += data[i];
        if (codes > 256)
          throw Error(label + ": cannot read the " + noun + " (a JPEG Huffman table of " + std::to_string(codes) +
                      " codes, more than 256)");
        t += 17 + codes;
      }
    }
    at = at + 2 + std::max<std::size_t>(length, 2);
  }
}

}  // namespace

ImageSize measure_image(const unsigned char* data, std::size_t size, const std::string& label, const char* noun) {
  if (const char* kind = image_kind(data, size); kind && std::strcmp(kind, "JPEG") == 0)
    check_jpeg_huffman_tables(data, size, label, noun);
  int w = 0, h = 0, channels = 0;
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      !stbi_info_from_memory(data, static_cast<int>(size), &w, &h, &channels)) {
    throw Error(label + ": cannot read the " + noun + " (" + stb_reason("its header is malformed") + ")");
  }
  if (w <= 0 || h <= 0 || static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) > kMaxImagePixels)
    throw Error(label + ": the " + noun + " is " + std::to_string(w) + " x " + std::to_string(h) +
                " pixels, over the budget of " + std::to_string(kMaxImageSide) + " x " + std::to_string(kMaxImageSide));
  return {w, h};
}

Image decode_image(const unsigned char* data, std::size_t size, const std::string& label) {
  if (!image_kind(data, size)) throw Error(label + ": not a PNG or JPEG image (by its first bytes)");
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw Error(label + ": image too large");
  if (std::strcmp(image_kind(data, size), "PNG") == 0) check_png_chunks(data, size, label, "image");
  measure_image(data, size, label, "image");
  int w = 0, h = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(data, static_cast<int>(size), &w, &h, &channels, 4);
  return take_stb_pixels(pixels, w, h, label);
}

namespace {

void require_pixels(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw Error(path + ": no image to write");
}

// stb's writers hand their output in pieces: gathered into one string.
void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  require_pixels(path, image);
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw Error(path + ": cannot encode the PNG image");
  write_file_atomically(path, png);  // leaves anything already there alone on failure
}

std::optional<ImageFormat> image_format_for(const std::string& path) {
  const std::size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "png") return ImageFormat::png;
  if (ext == "jpg" || ext == "jpeg") return ImageFormat::jpeg;
  return std::nullopt;
}

void write_jpeg(const std::string& path, const Image& image, int quality) {
  require_pixels(path, image);
  std::string jpeg;
  // Four components in: stb's JPEG writer drops the alpha.
  if (!stbi_write_jpg_to_func(append_bytes, &jpeg, image.width, image.height, 4, image.rgba.data(), quality))
    throw Error(path + ": cannot encode the JPEG image");
  write_file_atomically(path, jpeg);
}

void write_image(const std::string& path, const Image& image, ImageFormat format) {
  if (format == ImageFormat::jpeg) write_jpeg(path, image);
  else write_png(path, image);
}

ModelTextures load_model_textures(const Model& model) {
  ModelTextures t;
  TextureReader reader(model, t);
  if (model.submeshes.empty() && !model.texture_path.empty()) t.model_image = reader.file(model.texture_path);
  for (const Submesh& sub : model.submeshes) {
    int index = -1;
    if (!sub.texture_path.empty() || sub.embedded_texture >= 0) {
      try {
        index = sub.embedded_texture >= 0 ? reader.embedded(sub.embedded_texture) : reader.file(sub.texture_path);
      } catch (const Error& e) {
        t.warnings.push_back(std::string(e.what()) + "; mesh '" + sub.name +
                             "' (and any other using it) drawn in its material colour");
      }
    }
    t.submesh_images.push_back(index);
  }
  return t;
}

}  // namespace skinlab
