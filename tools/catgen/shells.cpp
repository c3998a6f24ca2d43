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

// A closed shell's triangles from `first` on (consistently wound) turned outwards when
// they enclose a negative volume, and its vertices from `first_vertex` on given
// area-weighted face normals.
void orient_and_shade(Asset& asset, std::size_t first, std::uint32_t first_vertex) {
  double volume = 0.0;
  for (std::size_t t = first; t < asset.triangles.size(); ++t) {
    const auto& tri = asset.triangles[t];
    volume += glm::dot(asset.positions[tri[0]], glm::cross(asset.positions[tri[1]], asset.positions[tri[2]]));
  }
  if (volume < 0.0)
    for (std::size_t t = first; t < asset.triangles.size(); ++t)
      std::swap(asset.triangles[t][1], asset.triangles[t][2]);
  for (std::size_t t = first; t < asset.triangles.size(); ++t) {
    const auto& tri = asset.triangles[t];
    const dvec3 n = glm::cross(asset.positions[tri[1]] - asset.positions[tri[0]],
                               asset.positions[tri[2]] - asset.positions[tri[0]]);
    for (std::uint32_t v : tri) asset.normals[v] += n;
  }
  for (std::size_t v = first_vertex; v < asset.positions.size(); ++v)
    asset.normals[v] = glm::normalize(asset.normals[v]);
}

// The surface of an nu x nv x 1 grid box, mapped through `place`: a closed shell.
// Triangles are wound by the box's outward directions; `place` must keep orientation.
template <class Place>
void add_box_shell(Asset& asset, int nu, int nv, int joint, Place place) {
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto first_vertex = static_cast<std::uint32_t>(asset.positions.size());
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
  orient_and_shade(asset, first, first_vertex);
}

// A lid is a wedge of a spherical shell between two half-planes through the eye's
// right axis (its elevations), so that turning it about that axis, as the blink
// does, moves its free edge by the same angle everywhere: closed, the two lids
// overlap along their whole length. (A band of constant latitude about the up axis
// barely moves at its ends, and left crescents of eyeball showing at the corners.)
void add_lid(Asset& asset, const Eye& eye, const Lid& lid, int joint) {
  const glm::dmat3 frame = eye.frame();
  // Degrees either side of the gaze's plane, to within a degree of the right axis's
  // poles (add_pole_cap covers the rest), so that no side of the eyeball shows past a
  // lid's end. Closer, the wedge's end faces would be slivers.
  const double half_width = 89.0;
  const bool upper = lid.far_elevation > lid.edge_elevation;
  // 16 x 15 cells: each under 14 degrees, so that a facet's sag (1 - cos 7 degrees, 0.7 %
  // of the radius) stays inside the 1 % gap between the upper lid's shell and the lower's.
  add_box_shell(asset, 16, 15, joint, [&](double u, double v, int w, dvec3& p, glm::dvec2& uv) {
    // u: across (the angle from the gaze's plane), v: from the free edge inwards,
    // w: inner or outer surface. The upper lid runs u from the cat's right to left,
    // the lower the other way, so that (u, v, w) stays right-handed in space for both.
    const double across = radians((upper ? -1.0 : 1.0) * half_width * (2.0 * u - 1.0));
    const double el = radians(lid.edge_elevation + v * (lid.far_elevation - lid.edge_elevation));
    const double r = eye.radius * (w == 0 ? lid.inner_radius : lid.outer_radius);
    const dvec3 local(std::sin(across), std::cos(across) * std::sin(el), std::cos(across) * std::cos(el));
    p = eye.center + r * (frame * local);
    uv = {kLidU0 + kSquareU * (0.05 + 0.9 * u), kSquareV * (0.05 + 0.9 * v)};
  });
}

// The lids stop a degree short of the poles of the eye's right axis, where a wedge
// narrows to nothing: a small cap on each pole, outside the upper lid (radii 1.21 to
// 1.25, in the socket's 1.28), covers that last degree. It is centred on the axis the
// lids turn about, so the lid joint carrying it turns it in place.
void add_pole_cap(Asset& asset, const Eye& eye, double side, int joint) {
  constexpr int kRing = 8;
  const glm::dmat3 frame = eye.frame();
  const double polar = radians(4.0);
  const auto first = asset.triangles.size();
  const auto base = static_cast<std::uint32_t>(asset.positions.size());
  for (const double radius : {1.21, 1.25}) {  // inner layer, then outer: centre, then the ring
    for (int k = -1; k < kRing; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kRing;
      const dvec3 local =
          k < 0 ? dvec3(side, 0.0, 0.0)
                : dvec3(side * std::cos(polar), std::sin(polar) * std::sin(a), std::sin(polar) * std::cos(a));
      asset.positions.push_back(eye.center + eye.radius * radius * (frame * local));
      asset.normals.push_back(dvec3(0.0));
      asset.uvs.push_back({kLidU0 + 0.5 * kSquareU, 0.5 * kSquareV});  // the lid's fur
      asset.weights.push_back(rigid(joint));
    }
  }
  const auto inner = [&](int k) { return base + 1 + static_cast<std::uint32_t>(k % kRing); };
  const auto outer = [&](int k) { return base + kRing + 2 + static_cast<std::uint32_t>(k % kRing); };
  for (int k = 0; k < kRing; ++k) {
    asset.triangles.push_back({base + kRing + 1, outer(k), outer(k + 1)});  // outer fan
    asset.triangles.push_back({base, inner(k + 1), inner(k)});              // inner fan, the other way
    asset.triangles.push_back({outer(k + 1), outer(k), inner(k)});          // the rim between them
    asset.triangles.push_back({outer(k + 1), inner(k), inner(k + 1)});
  }
  orient_and_shade(asset, first, base);
}

}  // namespace

void add_eyes_and_lids(Asset& asset, const Design& design) {
  for (const Eye& eye : design.eyes) {
    add_eye(asset, eye, 20, 12);
    add_lid(asset, eye, kUpperLid, eye.upper_lid_joint);
    add_lid(asset, eye, kLowerLid, eye.lower_lid_joint);
    add_pole_cap(asset, eye, 1.0, eye.upper_lid_joint);
    add_pole_cap(asset, eye, -1.0, eye.upper_lid_joint);
  }
}

}  // namespace catgen
