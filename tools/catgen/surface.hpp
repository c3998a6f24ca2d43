#pragma once
// From an implicit field to a clean closed triangle mesh: marching tetrahedra on a
// Kuhn-subdivided grid (watertight and 2-manifold by construction), then shortest-
// edge collapses under the link condition down to a triangle budget, then tangential
// relaxation with every vertex put back on the surface.
#include <array>
#include <cstdint>
#include <vector>

#include "tools/catgen/implicit.hpp"

namespace catgen {

struct TriMesh {
  std::vector<dvec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

TriMesh polygonize(const Field& field, dvec3 lo, dvec3 hi, double spacing);

// Collapses the shortest edges (midpoint moved onto the surface) while the mesh has
// more than `target_triangles`, never breaking manifoldness or folding a triangle.
void decimate(TriMesh& mesh, const Field& field, std::size_t target_triangles);

// Moves each vertex towards the centroid of its neighbours within the tangent plane,
// then back onto the surface; a move that would fold a triangle is skipped.
void relax(TriMesh& mesh, const Field& field, int iterations);

}  // namespace catgen
