#pragma once
// The precomputation of skinning with optimized centres of rotation (Le and
// Hodgins, "Real-time Skeletal Skinning with Optimized Centers of Rotation",
// SIGGRAPH 2016): every vertex i gets, once per rest mesh and weight set, a
// centre
//   p*_i = sum_t s(w_i, w_t) a_t v_t / sum_t s(w_i, w_t) a_t
// over the rest mesh's triangles t (a_t its area, v_t the mean of its corners,
// w_t the mean of their weight vectors), with the paper's weight similarity
//   s(w_p, w_v) = sum_{j != k} w_pj w_pk w_vj w_vk exp(-(w_pj w_vk - w_pk w_vj)^2 / sigma^2).
// The skinning itself (centres_of_rotation_skinning.hpp) rotates about p*_i by
// the blended quaternion and moves p*_i by the blended matrices.
//
// The evaluation is the formula itself, only organised: s is a sum over the
// joint pairs the two weight vectors share (it is 0 unless they share two), and a
// pair's term sees a triangle only through its two weights of the pair (x, y),
// a_t and a_t v_t. So triangles with the same weight vector are summed once,
// vertices with the same weights computed once, and each pair keeps the groups
// that carry it as arrays summed four at a time (centres_of_rotation_pair_sums.hpp),
// a pair's vertices together, on every thread of a pool. Sums are in double.
//
// A large model (past kCorExactWork terms) bins each pair's groups on a grid of
// its two weights and lets the vertices whose two weights of the pair fall in
// one cell of a grid twice as fine share one evaluation, carried to each by the
// sums' gradient: both errors are of second order in the cell, see kCorGrid.
// (Summing only the groups within c sigma in the exponent would not pay for
// sigma = 0.1: for two-joint weights (a + b = x + y = 1) d = a y - b x = a - x,
// and the window |a - x| < 5.3 sigma, where exp(-d^2 / sigma^2) > 1e-12, holds
// 1 - 0.47^2 = 78% of the pairs (a, x) for weights spread evenly over [0, 1].)
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/mesh.hpp"
#include "core/model/skin_weights.hpp"

namespace skinlab {

inline constexpr float kDefaultCorSigma = 0.1f;  // the paper's

struct CentresOfRotation {
  // One per point. A point whose weights sit on one joint (no blend: the method
  // is that joint's transform) or whose denominator is ~0 (no triangle with
  // similar weights) gets itself as its centre, which makes the skinned position
  // exactly linear blend skinning's.
  std::vector<glm::vec3> centres;
  std::size_t single_joint = 0;      // points on one joint
  std::size_t fallbacks = 0;         // points with two joints or more and no similar triangle: LBS
  std::size_t distinct_weights = 0;  // weight rows evaluated (points sharing a row share a centre)
  int weight_grid = 0;               // the pair weight grid used (0: exact), see kCorGrid
  float sigma = kDefaultCorSigma;
};

// Called now and then on the calling thread with steps done / steps in all (a
// large model's progress; a step is one evaluation of a joint pair's sums), first
// with done == 0 once the sums are set up, last with done == total; may be empty.
using CorProgress = std::function<void(std::size_t done, std::size_t total)>;

// The weight grid: 0 sums the formula exactly; G > 0 sums, for each joint pair,
// the groups whose two weights of the pair fall in one cell of side 1 / G as one
// bin at their P-weighted mean weights, keeping the first-order term of the
// moment's sum (the area's vanishes at the mean), and evaluates the vertices whose
// two weights fall in one cell of side 1 / (2 G) at their mean with the sums'
// gradient. kCorAutoGrid is exact unless that would sum more than kCorExactWork
// terms (a large imported model), then kCorGrid. Tested against the exact sums on
// the project's cat subdivided (32,710 vertices): 6e-6 of the size off at 128
// (the vertices' cells 1 / 256), 3e-5 at 64; the cats themselves are exact.
inline constexpr int kCorAutoGrid = -1, kCorGrid = 128;
inline constexpr double kCorExactWork = 2e8;

// The centres of `points` (weights `point_weights`, one row per point) against the
// triangles of `mesh` weighted by `mesh_weights` (one row per mesh vertex), on
// `threads` threads (0: the machine's). Throws Error for sizes that do not fit or
// sigma <= 0.
CentresOfRotation compute_centres_of_rotation(std::span<const glm::vec3> points, const SkinWeights& point_weights,
                                              const Mesh& mesh, const SkinWeights& mesh_weights,
                                              float sigma = kDefaultCorSigma, int threads = 0,
                                              const CorProgress& progress = {}, int weight_grid = kCorAutoGrid);

// The paper's s(w_p, w_v) for two dense weight vectors of the same length.
double weight_similarity(std::span<const double> wp, std::span<const double> wv, double sigma);

}  // namespace skinlab
