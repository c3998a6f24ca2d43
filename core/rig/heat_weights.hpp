#pragma once
// Bone heat (Baran & Popovic, "Automatic Rigging and Animation of 3D Characters",
// SIGGRAPH 2007), on the mesh welded by position and scaled to a diagonal of 1
// (rig_surface.hpp): each point is heated by the nearest bone segment
// (bone_segments.hpp) that it sees, a straight segment from it to the bone's nearest
// point crossing no triangle (triangle_bvh.hpp), from that distance; bones equally
// near (within kTie) share it, except that a leaf's point (always the end of its
// parent's segment) takes the tie with that segment alone: the points nearest a leaf
// joint follow it (an eyelid, a paw). Then heat_diffusion.hpp's solve.
//
// Where the paper leaves a weight undefined, every point still gets one:
//  - a point that sees no bone is heated through the surface by its neighbours
//    (the paper's rule; counted as `indirect`);
//  - a piece of surface (points joined by triangles) none of whose points sees a
//    bone, which the paper's system cannot solve, takes at each point the nearest
//    bone unseen as its source (counted as `fallback`), as does a point alone.
#include <span>

#include "core/rig/heat_diffusion.hpp"
#include "core/rig/weight_method.hpp"
#include "core/rig/weights_progress.hpp"

namespace skinlab {

inline constexpr double kTie = 1e-6;  // bones within (1 + kTie) of the nearest distance tie
// A point tries the kMaxTried nearest bones for one it sees (the cost of a point
// that sees none stays bounded); seeing none of them, it sees none.
inline constexpr std::size_t kMaxTried = 8;

// Where its phases start in the progress reported (WeightsProgress): about where
// they do in time past 20k vertices (the cat subdivided twice, 2 threads: the
// surface and its BVH 10%, visibility, factorization and solve about 30% each).
inline constexpr HeatProgressShares kHeatProgress{0.1f, 0.4f, 0.7f, 0.99f};

ComputedWeights heat_weights(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global,
                             int threads, WeightsProgress& progress);

}  // namespace skinlab
