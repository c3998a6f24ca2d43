#pragma once
// The automatic weights a model can be given in place of its own, with the names
// that --weights, the reports and the tests use, and what each computation reports.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/math/rigid_frame.hpp"
#include "core/model/mesh.hpp"
#include "core/model/skin_weights.hpp"
#include "core/rig/weights_progress.hpp"

namespace skinlab {

enum class WeightMethod {
  heat,      // "heat": Baran & Popovic 2007, bone heat on the surface (heat_weights.hpp)
  geodesic,  // "geodesic": Dionne & de Lasa 2013, geodesic voxel binding (geodesic_voxel_weights.hpp)
};
inline constexpr WeightMethod kWeightMethods[] = {WeightMethod::heat, WeightMethod::geodesic};

const char* weight_method_name(WeightMethod m);  // "heat", "geodesic"
std::optional<WeightMethod> parse_weight_method(std::string_view name);
std::string weight_method_names(std::string_view separator = {});  // "heat or geodesic", or "heat|geodesic"

// How the points (distinct positions) of a mesh got their weights.
struct WeightsReport {
  std::size_t vertices = 0, points = 0, triangles = 0;
  std::size_t direct = 0;    // heat: a bone visible from the point heats it; geodesic: a bone reached through the solid
  std::size_t indirect = 0;  // heat: no bone visible, heated through the surface by its neighbours (the paper's rule);
                             // geodesic: reached only across empty space (outside the solid)
  std::size_t fallback = 0;  // heat: in a piece of surface that sees no bone, heated by the nearest bone unseen;
                             // geodesic: reached by no bone, bound to the nearest bone in a straight line
  int max_influences = 0;
  int grid = 0;  // geodesic: voxels along the longest side
  double seconds = 0.0;
};

struct ComputedWeights {
  SkinWeights weights;  // one row per mesh vertex, at most kMaxInfluences, summing to 1
  WeightsReport report;
};

// The weights of `mesh` for the skeleton `parents` in its bind pose by `method`, on
// `threads` threads (the same weights, bit for bit, on any number), reporting how
// far it has come to `progress` when given (the same weights with or without it).
ComputedWeights compute_weights(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global,
                                WeightMethod method, int threads, WeightsProgress* progress = nullptr);

}  // namespace skinlab
