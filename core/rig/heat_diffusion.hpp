#pragma once
// Bone heat's linear algebra (Baran & Popovic 2007, section 4): per joint j the
// equilibrium of heat diffusing over the surface from sources at the points,
//   (-Delta + H) w_j = H p_j,
// with Delta the cotangent Laplacian and H_ii = c / d_i^2 (c = kHeatC) for a point heated
// by its bones from distance d_i (0 for a point without a source). Multiplied by
// the lumped (barycentric) areas M it is symmetric positive definite,
//   (L + M H) w_j = M H p_j,
// factored once (Eigen's SimplicialLDLT) and solved for every joint that heats a
// point, eight joints a sweep over the factor, the sweeps split over threads (each
// column's arithmetic as if alone: the same weights on any thread count).
#include <cstdint>
#include <vector>

#include "core/model/skin_weights.hpp"
#include "core/rig/rig_surface.hpp"
#include "core/rig/weights_progress.hpp"

namespace skinlab {

// The sources: point i is heated from distance[i] (> 0; 0: no source) by the bones
// of its run first[i] .. first[i + 1] in joint/share (shares summing to 1).
struct HeatSources {
  std::vector<double> distance;
  std::vector<std::uint32_t> first{0};
  std::vector<int> joint;
  std::vector<double> share;
  void add_point(double d) {
    distance.push_back(d);
    first.push_back(static_cast<std::uint32_t>(joint.size()));
  }
  void add_share(int j, double s) {  // to the point added last
    joint.push_back(j);
    share.push_back(s);
    ++first.back();
  }
};

// Robustness: each cotangent clamped to [0, kMaxCotangent] (a degenerate or tiny
// triangle then ties its corners together instead of making the matrix indefinite;
// an obtuse angle adds nothing), each point's area at least kMinArea (in the
// normalized units: the model's diagonal is 1) and distances at least kMinDistance.
inline constexpr double kMaxCotangent = 1e3;
// The paper leaves c free; Blender's implementation uses 1. Measured on the course
// cat over its clip (lbs), c = 1 loses 19% of the volume where the painted weights
// lose 15%; c = 4 tightens the blends between bones enough to lose 17% (edge change
// 0.028 against the painted 0.042), and changes nothing at the cylinder's joint.
inline constexpr double kHeatC = 4.0;
inline constexpr double kMinArea = 1e-12;
inline constexpr double kMinDistance = 1e-4;

// The pieces of `s` joined by triangles: each point's piece, numbered from 0 in the
// order of their first point.
std::vector<std::uint32_t> surface_pieces(const RigSurface& s, std::uint32_t& piece_count);

// Where a computation that ends in diffuse_heat reports its phases to start, as
// fractions of the whole (WeightsProgress): the sources' phase (bone heat's
// visibility), the factorization and the solve, and where the solve ends.
struct HeatProgressShares {
  float sources, factorization, solve, end;
};

// Every point's weights: the joints' solutions, each row through keep_largest. Every
// piece of the surface must have a source (the system is singular otherwise).
// Reports the factorization and then each sweep of the solve to `progress`.
std::vector<std::vector<JointWeight>> diffuse_heat(const RigSurface& s, const HeatSources& sources, int threads,
                                                   WeightsProgress& progress, const HeatProgressShares& shares);

// Rows per point to the mesh's rows (point_of).
SkinWeights rows_to_vertices(const RigSurface& s, const std::vector<std::vector<JointWeight>>& rows);

}  // namespace skinlab
