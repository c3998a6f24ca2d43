#pragma once
// The deformation step shared by export, render, measure and inspect: a posed
// model's surface by the method and on the processor the options name.
#include <memory>
#include <vector>

#include "app/common/option_values.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/centres_cache.hpp"
#include "core/skin/skinning_method.hpp"

namespace skinlab::cli {

// cor's centres for one command's run: --cor-sigma, and the cache they are kept in
// for the run (its computation of a large model shows its progress on stderr when
// that is a terminal). Copies share the cache.
struct CorChoice {
  float sigma = kDefaultCorSigma;
  std::shared_ptr<const CentresCache> cache;
  CentresSource centres() const { return {cache.get(), sigma}; }
};

// Reads --cor-sigma; UsageError for a value that is not > 0. choose_deform calls it.
CorChoice choose_cor(const Options& options);

struct DeformChoice {
  std::string skinning = "cpu";                          // --skinning cpu|gpu
  SkinningMethod method = SkinningMethod::linear_blend;  // --method
  CorChoice cor;                                         // --cor-sigma, for cor
};

// Reads --skinning (the command's default; cpu for a command that takes none),
// --method and --cor-sigma; UsageError for values that are not offered.
DeformChoice choose_deform(const Options& options);

// Skinned positions and normals, in the mesh's vertex order.
void deform(const Model& model, const Pose& pose, const DeformChoice& choice, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals);

}  // namespace skinlab::cli
