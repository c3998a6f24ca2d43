// write_obj: what a reader parses back is bit for bit what was written.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/obj_writer.hpp"
#include "tests/core/scratch_dir.hpp"

using namespace skinlab;

TEST_CASE("write_obj writes every float so that it reads back exactly", "[obj_writer]") {
  // Values that 7 significant digits would round: neighbours one ulp apart, a
  // small offset from a large coordinate, thirds.
  const float one_up = std::nextafter(1.0f, 2.0f);
  const std::vector<glm::vec3> positions = {
      {0.1f, one_up, 1.0f / 3.0f}, {12345.678f, 12345.679f, -7.0e-8f}, {3.14159274f, -2.0f / 3.0f, 1.0e30f}};
  const std::vector<glm::vec3> normals = {{0.0f, 0.6f, 0.8f}, {1.0f / 3.0f, 2.0f / 3.0f, 2.0f / 3.0f}, {0, 0, 1}};
  const std::vector<glm::vec2> uvs = {{1.0f / 7.0f, one_up}, {0.5f, 0.25f}, {0.999999f, 0.0f}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  test::ScratchDir dir("obj_writer");
  const std::string path = (dir.path() / "exact.obj").string();
  write_obj(path, {&positions, &normals, &uvs, &indices, "exact"});

  std::ifstream in(path);
  std::vector<float> v, vt, vn;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    std::vector<float>* out = tag == "v" ? &v : tag == "vt" ? &vt : tag == "vn" ? &vn : nullptr;
    if (!out) continue;
    for (std::string word; words >> word;) out->push_back(std::strtof(word.c_str(), nullptr));
  }
  REQUIRE(v.size() == 9);
  REQUIRE(vt.size() == 6);
  REQUIRE(vn.size() == 9);
  for (std::size_t i = 0; i < 9; ++i) {
    CHECK(v[i] == positions[i / 3][static_cast<int>(i % 3)]);
    CHECK(vn[i] == normals[i / 3][static_cast<int>(i % 3)]);
  }
  for (std::size_t i = 0; i < 6; ++i) CHECK(vt[i] == uvs[i / 2][static_cast<int>(i % 2)]);
}
