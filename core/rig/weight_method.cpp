#include "core/rig/weight_method.hpp"

#include <chrono>

#include "core/names.hpp"
#include "core/rig/geodesic_voxel_weights.hpp"
#include "core/rig/heat_weights.hpp"

namespace skinlab {

constexpr Named<WeightMethod> kWeightMethodNames[] = {
    {WeightMethod::heat, "heat"},
    {WeightMethod::geodesic, "geodesic"},
};

const char* weight_method_name(WeightMethod m) { return name_of(kWeightMethodNames, m); }

std::optional<WeightMethod> parse_weight_method(std::string_view name) { return value_named(kWeightMethodNames, name); }

std::string weight_method_names(std::string_view separator) { return joined_names(kWeightMethodNames, separator); }

ComputedWeights compute_weights(const Mesh& mesh, std::span<const int> parents, std::span<const RigidFrame> bind_global,
                                WeightMethod method, int threads, WeightsProgress* progress) {
  const auto start = std::chrono::steady_clock::now();
  WeightsProgress unread;  // when no one reads it
  WeightsProgress& p = progress ? *progress : unread;
  ComputedWeights out = method == WeightMethod::heat ? heat_weights(mesh, parents, bind_global, threads, p)
                                                     : geodesic_voxel_weights(mesh, parents, bind_global, threads, p);
  out.report.max_influences = max_influences(out.weights);
  p.finish();
  out.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace skinlab
