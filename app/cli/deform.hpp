#pragma once
// The deformation step shared by export, render, measure and inspect: a posed
// model's surface by the method and on the processor the options name.
#include <vector>

#include "app/common/option_values.hpp"
#include "core/anim/pose.hpp"
#include "core/skin/skinning_method.hpp"

namespace skinlab::cli {

struct DeformChoice {
  std::string skinning = "cpu";  // --skinning cpu|gpu
  SkinningMethod method = SkinningMethod::linear_blend;  // --method (and --cor-sigma for cor)
};

// Reads --skinning (default `default_skinning`) and --method; UsageError for
// values that are not offered.
DeformChoice choose_deform(const Options& options, const std::string& default_skinning);

// --cor-sigma S: the centres of rotation's sigma (core's set_cor_sigma) for this
// run; UsageError for a value that is not > 0. Also shows a large model's
// precomputation progress on stderr when it is a terminal. choose_deform calls it.
void apply_cor_sigma(const Options& options);

// Skinned positions and normals, in the mesh's vertex order.
void deform(const Model& model, const Pose& pose, const DeformChoice& choice, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals);

}  // namespace skinlab::cli
