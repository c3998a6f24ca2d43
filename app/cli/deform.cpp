#include "app/cli/deform.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "core/skin/skin.hpp"
#include "gpu/headless.hpp"

namespace skinlab::cli {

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

CorChoice choose_cor(const Options& options) {
  CorChoice c;
  if (options.has("--cor-sigma")) c.sigma = parse_cor_sigma(options.get("--cor-sigma"));
  c.cache = std::make_shared<const CentresCache>(show_cor_progress);
  return c;
}

DeformChoice choose_deform(const Options& options) {
  DeformChoice c;
  c.skinning = options.get("--skinning");
  if (c.skinning.empty()) c.skinning = "cpu";
  parse_skinning(c.skinning);  // gpu or cpu
  c.method = parse_method(options.get("--method"));
  c.cor = choose_cor(options);
  return c;
}

void deform(const Model& model, const Pose& pose, const DeformChoice& choice, std::vector<glm::vec3>& positions,
            std::vector<glm::vec3>& normals) {
  // Both throw Error (one line, exit 2) for a model with scaled joints under dqs:
  // dual_quaternion_refusal's message, on the GPU as on the CPU.
  if (choice.skinning == "gpu") {
    // The renderer's own skinning program, read back by transform feedback (OSMesa).
    gpu::skin_on_gpu_headless(model, pose, positions, normals, choice.method, choice.cor.centres());
    return;
  }
  skin(model, pose, choice.method, positions, normals, nullptr,
       skinning_centres(choice.cor.centres(), model, pose, choice.method).get());
}

}  // namespace skinlab::cli
