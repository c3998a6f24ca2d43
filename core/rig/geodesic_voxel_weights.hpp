#pragma once
// Geodesic voxel binding (Dionne & de Lasa, "Geodesic Voxel Binding for Production
// Character Meshes", SCA 2013): weights from distances to the bones measured through
// the model's volume rather than along straight lines, so that nothing the surface
// is made of (pieces, seams, holes, non-manifold edges, parts that cross) can leave a
// vertex without one.
//
//  1. A grid of kGeodesicGrid cells along the longest side of the box of the welded,
//     normalized mesh and its bones (rig_surface.hpp), two cells of margin around.
//  2. Surface cells: every cell a triangle passes through (sampled at a third of a
//     cell), and every point's cell. Outside: the cells reached from the margin
//     without crossing a surface cell (6-connected). Solid: the others.
//  3. Each joint's seeds are the cells its bones (bone_segments.hpp) pass through, at
//     their centre's distance from the bone. Its distance reaches every solid cell by
//     Dijkstra over 26 neighbours, steps as long as the centres are apart; a step
//     through an outside cell within kGeodesicBand cells of the solid costs
//     kOutsideCost times as much, so a piece the solid does not join to a bone (a
//     shell beside the body, a bone outside it) is still reached, later.
//  4. A point's distance to a joint: the trilinear blend of the 8 cell centres around
//     it (continuous in the point: the same weights at any scale); its weights
//       w_j  proportional to  ((1 - a) d_j + a d_j^2)^-p,   d_j in cells (at least 1/2), a = kFalloff,
//     p = kFalloffPower (the paper's falloff form; p = 3 and 56 cells measured best of
//     p 2-4 and 40-128 cells for the course cat's volume over its clip), then keep_largest. A point no joint reaches at
//     all takes the nearest bone in a straight line (counted as `fallback`).
// Vertices sharing a position are one point: seams get one row.
#include <span>

#include "core/rig/heat_diffusion.hpp"
#include "core/rig/weight_method.hpp"
#include "core/rig/weights_progress.hpp"

namespace skinlab {

inline constexpr int kGeodesicGrid = 56;
inline constexpr int kGeodesicBand = 2;
inline constexpr double kOutsideCost = 4.0;
inline constexpr double kFalloff = 0.5;
inline constexpr double kFalloffPower = 3.0;

// Where the phases start in the progress reported (WeightsProgress), as fractions of
// the whole: the voxels, the distances (one step a joint), the points' weighting,
// and where that ends.
struct GeodesicProgressShares {
  float voxels, distances, weighting, end;
};
// About where they do in time (the cat subdivided twice, 2 threads: the surface and
// voxels 5%, the distances 35% (most of the time on the cats), the points 60%).
inline constexpr GeodesicProgressShares kGeodesicProgress{0.03f, 0.06f, 0.4f, 0.99f};

ComputedWeights geodesic_voxel_weights(const Mesh& mesh, std::span<const int> parents,
                                       std::span<const RigidFrame> bind_global, int threads, WeightsProgress& progress,
                                       int grid = kGeodesicGrid);

// The same voxel distances turned into bone heat's sources instead (the candidate
// compared with it, bench weights --candidates): each point heated by the joint
// nearest through the volume, from that distance (in the normalized units).
// Its progress: the voxels' phases, then bone heat's factorization and solve.
inline constexpr GeodesicProgressShares kGeodesicSourcesProgress{0.02f, 0.04f, 0.25f, 0.5f};
inline constexpr HeatProgressShares kGeodesicSourcesHeatProgress{0.25f, 0.5f, 0.75f, 0.99f};
ComputedWeights heat_with_geodesic_sources(const Mesh& mesh, std::span<const int> parents,
                                           std::span<const RigidFrame> bind_global, int threads,
                                           WeightsProgress& progress, int grid = kGeodesicGrid);

}  // namespace skinlab
