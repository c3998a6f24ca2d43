#pragma once
// The cat as written to disk: a triangle mesh with one normal, texture coordinate
// and weight row per vertex, the skeleton, the clips and the texture.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "tools/catgen/design.hpp"

namespace catgen {

inline constexpr int kInfluences = 6;

struct Influence {
  int joint = 0;
  double weight = 0.0;
};

struct Asset {
  std::vector<dvec3> positions, normals;
  std::vector<glm::dvec2> uvs;
  std::vector<std::array<Influence, kInfluences>> weights;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct LocalFrame {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  dvec3 translation{0.0};
};

struct ClipKeys {
  std::string name;
  std::vector<std::vector<LocalFrame>> keys;  // keys[k][joint]
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// The texture's layout: the body is a side projection (along x) of the rectangle
// z in [kZ0, kZ1], y in [kY0, kY1] onto the top three quarters of the image; the
// bottom quarter holds the iris square and the eyelid square.
inline constexpr int kTextureWidth = 1024, kTextureHeight = 512;
inline constexpr double kZ0 = -40.0, kZ1 = 32.0, kY0 = -1.0, kY1 = 41.0;
inline constexpr double kBodyV0 = 0.25;                 // body: v in [kBodyV0, 1]
inline constexpr double kIrisU0 = 0.0, kLidU0 = 0.125;  // squares of width 0.125, v in [0, 0.25]
inline constexpr double kSquareU = 0.125, kSquareV = 0.25;

glm::dvec2 body_uv(const dvec3& p);

// The pieces of the generator, in the order main runs them.
void add_body(Asset& asset, const Design& design, std::size_t target_triangles);
void add_eyes_and_lids(Asset& asset, const Design& design);
Image paint_texture(const Design& design);
std::vector<ClipKeys> make_clips(const Design& design);

// Writes cat.obj, cat.skeleton, cat.names, cat.png and one CLIP.animations per clip.
void write_files(const std::string& dir, const Asset& asset, const Design& design, const std::vector<ClipKeys>& clips,
                 const Image& texture);

}  // namespace catgen
