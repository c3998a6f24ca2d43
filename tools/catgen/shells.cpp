// The eyes (closed spheres) and the eyelids (closed shells: a band of a sphere given
// thickness), each carried rigidly by its own joint.
#include <cmath>
#include <map>
#include <numbers>

#include "tools/catgen/asset.hpp"

namespace catgen {

namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::array<Influence, kInfluences> rigid(int joint) {
  std::array<Influence, kInfluences> row{};
  row[0] = {joint, 1.0};
  return row;
}

// A UV sphere in the eye's frame; texture coordinates: the front view of the eye
// inside the iris square.
void add_eye(Asset& asset, const Eye& eye, int slices, int stacks) {
  const glm::dmat3 frame = eye.frame();
  const auto base = static_cast<std::uint32_t>(asset.positions.size());
  auto push = [&](const dvec3& local) {
    asset.positions.push_back(eye.center + eye.radius * (frame * local));
    asset.normals.push_back(frame * local);
    const double margin = 0.9;
    asset.uvs.push_back(
        {kIrisU0 + kSquareU * (0.5 + 0.5 * margin * local.x), kSquareV * (0.5 + 0.5 * margin * local.y)});
    asset.weights.push_back(rigid(eye.eye_joint));
  };
  // Poles on the eye's up axis, so that the gaze (z) looks at a smooth band.
  push({0.0, 1.0, 0.0});
  for (int i = 1; i < stacks; ++i) {
    const double polar = std::numbers::pi * i / stacks;
    for (int k = 0; k < slices; ++k) {
      const double az = 2.0 * std::numbers::pi * k / slices;
      push({std::sin(polar) * std::sin(az), std::cos(polar), std::sin(polar) * std::cos(az)});
    }
  }
  push({0.0, -1.0, 0.0});
  const std::uint32_t bottom = base + 1 + static_cast<std::uint32_t>((stacks - 1) * slices);
  auto ring = [&](int i, int k) { return base + 1 + static_cast<std::uint32_t>((i - 1) * slices + (k % slices)); };
  for (int k = 0; k < slices; ++k) asset.triangles.push_back({base, ring(1, k), ring(1, k + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int k = 0; k < slices; ++k) {
      asset.triangles.push_back({ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)});
      asset.triangles.push_back({ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)});
    }
  for (int k = 0; k < slices; ++k) asset.triangles.push_back({bottom, ring(stacks - 1, k + 1), ring(stacks - 1, k)});
}

// The surface of an nu x nv x 1 grid box, mapped through `place`: a closed shell.
// Triangles are wound by the box's outward directions; `place` must keep orientation.
template <class Place>
void add_box_shell(Asset& asset, int nu, int nv, int joint, Place place) {
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    const std::array<int, 3> key{i, j, k};
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(asset.positions.size());
    dvec3 p;
    glm::dvec2 uv;
    place(double(i) / nu, double(j) / nv, k, p, uv);
    asset.positions.push_back(p);
    asset.normals.push_back(dvec3(0.0));
    asset.uvs.push_back(uv);
    asset.weights.push_back(rigid(joint));
    index.emplace(key, id);
    return id;
  };
  const auto first = static_cast<std::uint32_t>(asset.triangles.size());
  // A quad a b c d counter-clockwise seen from outside, by its corners' grid keys. The
  // corners are made last to first, in sequence: the order gcc evaluated them in as
  // arguments (an unspecified order; clang's differs) when the committed cat was written.
  using Key = std::array<int, 3>;
  auto quad = [&](const Key& ka, const Key& kb, const Key& kc, const Key& kd) {
    const std::uint32_t d = vertex(kd[0], kd[1], kd[2]), c = vertex(kc[0], kc[1], kc[2]);
    const std::uint32_t b = vertex(kb[0], kb[1], kb[2]), a = vertex(ka[0], ka[1], ka[2]);
    asset.triangles.push_back({a, b, c});
    asset.triangles.push_back({a, c, d});
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      quad({i, j, 1}, {i + 1, j, 1}, {i + 1, j + 1, 1}, {i, j + 1, 1});  // +w
      quad({i, j, 0}, {i, j + 1, 0}, {i + 1, j + 1, 0}, {i + 1, j, 0});  // -w
    }
  for (int i = 0; i < nu; ++i) {
    quad({i, 0, 0}, {i + 1, 0, 0}, {i + 1, 0, 1}, {i, 0, 1});      // -v
    quad({i, nv, 0}, {i, nv, 1}, {i + 1, nv, 1}, {i + 1, nv, 0});  // +v
  }
  for (int j = 0; j < nv; ++j) {
    quad({0, j, 0}, {0, j, 1}, {0, j + 1, 1}, {0, j + 1, 0});      // -u
    quad({nu, j, 0}, {nu, j + 1, 0}, {nu, j + 1, 1}, {nu, j, 1});  // +u
  }
  // Wound outwards when the shell encloses a positive volume.
  double volume = 0.0;
  for (std::size_t t = first; t < asset.triangles.size(); ++t) {
    const auto& tri = asset.triangles[t];
    volume += glm::dot(asset.positions[tri[0]], glm::cross(asset.positions[tri[1]], asset.positions[tri[2]]));
  }
  if (volume < 0.0)
    for (std::size_t t = first; t < asset.triangles.size(); ++t)
      std::swap(asset.triangles[t][1], asset.triangles[t][2]);
  // Normals: area-weighted face normals.
  for (std::size_t t = first; t < asset.triangles.size(); ++t) {
    const auto& tri = asset.triangles[t];
    const dvec3 n = glm::cross(asset.positions[tri[1]] - asset.positions[tri[0]],
                               asset.positions[tri[2]] - asset.positions[tri[0]]);
    for (std::uint32_t v : tri) asset.normals[v] += n;
  }
  for (const auto& [key, v] : index) asset.normals[v] = glm::normalize(asset.normals[v]);
}

void add_lid(Asset& asset, const Eye& eye, const Lid& lid, int joint) {
  const glm::dmat3 frame = eye.frame();
  const double half_width = 78.0;  // degrees of azimuth either side of the gaze
  const bool upper = lid.far_elevation > lid.edge_elevation;
  add_box_shell(asset, 14, 6, joint, [&](double u, double v, int w, dvec3& p, glm::dvec2& uv) {
    // u: azimuth, v: from the free edge inwards, w: inner or outer surface. The
    // upper lid runs u from the cat's right to left, the lower the other way, so
    // that (u, v, w) stays right-handed in space for both.
    const double az = radians((upper ? -1.0 : 1.0) * half_width * (2.0 * u - 1.0));
    const double el = radians(lid.edge_elevation + v * (lid.far_elevation - lid.edge_elevation));
    const double r = eye.radius * (w == 0 ? lid.inner_radius : lid.outer_radius);
    const dvec3 local(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    p = eye.center + r * (frame * local);
    uv = {kLidU0 + kSquareU * (0.05 + 0.9 * u), kSquareV * (0.05 + 0.9 * v)};
  });
}

}  // namespace

void add_eyes_and_lids(Asset& asset, const Design& design) {
  for (const Eye& eye : design.eyes) {
    add_eye(asset, eye, 20, 12);
    add_lid(asset, eye, kUpperLid, eye.upper_lid_joint);
    add_lid(asset, eye, kLowerLid, eye.lower_lid_joint);
  }
}

}  // namespace catgen
