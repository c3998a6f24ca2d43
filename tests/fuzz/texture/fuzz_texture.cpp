// Texture decoding (core/io/image_file.hpp): the magic bytes, stbi_info's measure
// against the pixel budget, then stb's decoder, on an image held in memory (an
// embedded texture's path; a texture file's bytes go the same way).
#include "core/io/image_file.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string label = "input.png";
  skinlab::fuzz::expect_value_or_error(label, [&] {
    const skinlab::Image image = skinlab::decode_image(data, size, label);
    const skinlab::ImageSize measured = skinlab::measure_image(data, size, label, "texture");
    // What was decoded is what the header said.
    if (image.width != measured.width || image.height != measured.height) __builtin_trap();
  });
  return 0;
}
