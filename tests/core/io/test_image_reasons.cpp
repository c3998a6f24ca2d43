// stb's failure reasons in the image errors are printable ASCII on one line: stb
// quotes an unknown PNG chunk's four type bytes, which a file may make a newline or
// any byte (found by tests/fuzz/texture; its input is in tests/fuzz/texture/regressions).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/io/image_file.hpp"

using namespace skinlab;

namespace {

void append_chunk(std::vector<unsigned char>& png, const std::string& type, const std::vector<unsigned char>& body) {
  const auto n = static_cast<std::uint32_t>(body.size());
  for (const int shift : {24, 16, 8, 0}) png.push_back(static_cast<unsigned char>(n >> shift));
  png.insert(png.end(), type.begin(), type.end());
  png.insert(png.end(), body.begin(), body.end());
  png.insert(png.end(), 4, 0);  // the CRC, which stb does not check
}

}  // namespace

TEST_CASE("an unknown critical PNG chunk named with a newline is refused on one printable line", "[image][errors]") {
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  append_chunk(png, "IHDR", {0, 0, 0, 2, 0, 0, 0, 2, 8, 2, 0, 0, 0});  // 2 x 2, 8-bit RGB
  append_chunk(png, std::string("A\n\x01Z", 4), {});  // upper-case first letter: critical
  try {
    decode_image(png.data(), png.size(), "t.png");
    FAIL("decoded");
  } catch (const Error& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m == "t.png: cannot read the image (A??Z PNG chunk not known)");
  }
}

TEST_CASE("a PNG chunk longer than the bytes left is refused before stb reserves it", "[image][errors]") {
  // An 87-byte file whose IDAT declared 1,229,209,940 bytes had stb allocate 2 GB (found
  // by tests/fuzz/texture as a timeout under ASan).
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  append_chunk(png, "IHDR", {0, 0, 0, 4, 0, 0, 0, 3, 8, 6, 0, 0, 0});
  const std::size_t idat = png.size();
  append_chunk(png, "IDAT", {1, 2, 3});
  png[idat] = 0x49;  // length 0x49444154: 1,229,209,940
  png[idat + 1] = 0x44;
  png[idat + 2] = 0x41;
  png[idat + 3] = 0x54;
  const std::string want = "t.png: cannot read the image (a PNG chunk of 1229209940 bytes runs past the file's end at byte " +
                           std::to_string(png.size()) + ")";
  try {
    decode_image(png.data(), png.size(), "t.png");
    FAIL("decoded");
  } catch (const Error& e) {
    CHECK(std::string(e.what()) == want);
  }
}
