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
  append_chunk(png, std::string("A\n\x01Z", 4), {});                   // upper-case first letter: critical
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
  const std::string want =
      "t.png: cannot read the image (a PNG chunk of 1229209940 bytes runs past the file's end at byte " +
      std::to_string(png.size()) + ")";
  try {
    decode_image(png.data(), png.size(), "t.png");
    FAIL("decoded");
  } catch (const Error& e) {
    CHECK(std::string(e.what()) == want);
  }
}

TEST_CASE("a JPEG Huffman table of more than 256 codes is refused before stb builds it", "[image][errors]") {
  // stb's table holds 257 code sizes; Debian's stb wrote past it (found by
  // tests/fuzz/texture as an out-of-bounds index). Counts 255 + 2 = 257 codes.
  const std::size_t length = 2 + 17 + 257;
  std::vector<unsigned char> jpeg = {
      0xff, 0xd8, 0xff, 0xc4, static_cast<unsigned char>(length >> 8), static_cast<unsigned char>(length & 0xff),
      0x00};                                                                   // a DC table, id 0
  for (int i = 0; i < 16; ++i) jpeg.push_back(i == 0 ? 255 : i == 1 ? 2 : 0);  // the codes of each length
  for (int i = 0; i < 257; ++i) jpeg.push_back(0x01);
  jpeg.push_back(0xff);
  jpeg.push_back(0xd9);
  for (const std::size_t given : {jpeg.size(), std::size_t{64}}) {  // the whole file, or a header's first bytes
    INFO(given << " bytes");
    try {
      measure_image(jpeg.data(), given, "t.jpg", "texture");
      FAIL("measured");
    } catch (const Error& e) {
      CHECK(std::string(e.what()) ==
            "t.jpg: cannot read the texture (a JPEG Huffman table of 257 codes, more than 256)");
    }
  }
}

TEST_CASE("a JPEG Huffman table whose counts run past its segment is measured as stb reads it", "[image][errors]") {
  // stb reads the 16 counts of a table whole, whatever the segment's length says
  // (found by tests/fuzz/texture): a second table starting 6 bytes before the
  // segment's end has counts 200 + 100 = 300 codes, 5 of its counts inside it.
  const std::size_t length = 2 + 17 + 1 + 6;  // one table of one code, then 6 bytes of the next
  std::vector<unsigned char> jpeg = {0xff, 0xd8, 0xff, 0xc4, 0x00, static_cast<unsigned char>(length), 0x00};
  for (int i = 0; i < 16; ++i) jpeg.push_back(i == 0 ? 1 : 0);
  jpeg.push_back(0x00);  // its one value
  jpeg.push_back(0x01);  // the next table: class 0, id 1
  for (int i = 0; i < 16; ++i) jpeg.push_back(i == 0 ? 0 : i == 1 ? 0 : i == 7 ? 200 : i == 8 ? 100 : 0);
  jpeg.push_back(0xff);
  jpeg.push_back(0xd9);
  try {
    measure_image(jpeg.data(), jpeg.size(), "t.jpg", "texture");
    FAIL("measured");
  } catch (const Error& e) {
    CHECK(std::string(e.what()) == "t.jpg: cannot read the texture (a JPEG Huffman table of 300 codes, more than 256)");
  }
}
