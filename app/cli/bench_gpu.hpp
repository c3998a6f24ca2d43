#pragma once
// `skinlab-cli bench gpu`: frames per second of N cats drawn off screen (OSMesa),
// by GPU skinning, by the CPU path and pre-skinned with the static shader.
#include <string>

#include "app/common/options.hpp"

namespace skinlab::cli {

// `model`: what load_model reads (the course's cat by default).
int bench_gpu(const Options& o, const std::string& model);

}  // namespace skinlab::cli
