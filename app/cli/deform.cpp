#include "app/cli/deform.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "core/skin/centres_of_rotation.hpp"
#include "core/skin/skin.hpp"
#include "gpu/headless.hpp"

namespace skinlab::cli {

DeformChoice choose_deform(const Options& options, const std::string& default_skinning) {
  DeformChoice c;
  c.skinning = options.get("--skinning", default_skinning);
  parse_skinning(c.skinning);  // gpu or cpu
  c.method = parse_method(options.get("--method", skinning_method_name(SkinningMethod::linear_blend)));
  apply_cor_sigma(options);
  return c;
}

namespace {

// A precomputation that lasts (a large model), on a terminal: "centres of
// rotation: 45%", redrawn, from half a second after its start.
void show_cor_progress(std::size_t done, std::size_t total) {
  using Clock = std::chrono::steady_clock;
  static Clock::time_point start;
  static bool shown = false;
  if (!isatty(fileno(stderr))) return;
  if (done == 0) start = Clock::now(), shown = false;
  if (total == 0 || (!shown && Clock::now() - start < std::chrono::milliseconds(500))) return;
  shown = true;
  std::fprintf(stderr, "\rcentres of rotation: %3zu%%", 100 * done / total);
  if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace

void apply_cor_sigma(const Options& options) {
  set_cor_progress(show_cor_progress);
  if (!options.has("--cor-sigma")) return;
  const double sigma = options.number("--cor-sigma", kDefaultCorSigma);
  if (!(sigma > 0.0)) throw UsageError("--cor-sigma expects a number > 0, not '" + options.get("--cor-sigma") + "'");
  set_cor_sigma(static_cast<float>(sigma));
}

void deform(const Model& model, const Pose& pose, const DeformChoice& choice, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals) {
  // Both throw Error (one line, exit 2) for a model with scaled joints under dqs:
  // dual_quaternion_refusal's message, on the GPU as on the CPU.
  if (choice.skinning == "gpu") {
    // The renderer's own skinning program, read back by transform feedback (OSMesa).
    gpu::skin_on_gpu_headless(model, pose, positions, normals, choice.method);
    return;
  }
  skin(model, pose, choice.method, positions, normals);
}

}  // namespace skinlab::cli
