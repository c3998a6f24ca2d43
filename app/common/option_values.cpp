#include "app/common/option_values.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/io/assimp_import.hpp"

namespace skinlab {

const char* default_model_name() { return "cat"; }

double parse_number(const std::string& option, const std::string& text) {
  double x = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (ec != std::errc() || ptr != end || !std::isfinite(x))
    throw UsageError(option + " expects a finite number, not '" + text + "'");
  return x;
}

int parse_integer(const std::string& option, const std::string& text, int min_value) {
  int x = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (ec != std::errc() || ptr != end || x < min_value)
    throw UsageError(option + " expects an integer" +
                     (min_value == INT_MIN ? std::string() : " >= " + std::to_string(min_value)) + ", not '" + text +
                     "'");
  return x;
}

glm::ivec2 parse_size(const std::string& text) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const char* end = text.data() + text.size();
    const auto [pw, ew] = std::from_chars(text.data(), text.data() + x, w);
    const auto [ph, eh] = std::from_chars(text.data() + x + 1, end, h);
    ok = ew == std::errc() && pw == text.data() + x && eh == std::errc() && ph == end;
  }
  if (!ok || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size expects WIDTHxHEIGHT between 16x16 and 8192x8192, not '" + text + "'");
  return {w, h};
}

void for_each_show_item(const std::string& list, const char* known, const std::function<bool(std::string_view)>& item) {
  std::string_view rest = list;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view one = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    if (!one.empty() && !item(one))
      throw UsageError("--show: unknown item '" + std::string(one) + "' (expected a comma-separated list of " + known +
                       ")");
  }
}

void read_show_list(const std::string& list, const std::string& known, gpu::DisplayOptions& d,
                    const std::function<bool(std::string_view)>& extra) {
  gpu::DisplayOptions out = d;
  out.mesh = out.skeleton = out.joint_axes = out.wireframe = out.ground = out.bind_ghost = false;
  out.texture = true;
  out.colouring = gpu::Colouring::shaded;
  for_each_show_item(list, known.c_str(), [&](std::string_view item) {
    if (gpu::show_item(item, out) || item == "texture") return true;
    if (item == "untextured") {
      out.texture = false;
      return true;
    }
    return extra && extra(item);
  });
  d = out;
}

int require_clip(const Model& model, const std::string& name) {
  if (model.clips.empty()) throw UsageError("--clip: " + model.name + " has no clips");
  const int c = model.find_clip(name);
  if (c >= 0) return c;
  std::string names;
  for (const Clip& clip : model.clips) names += (names.empty() ? "" : ", ") + clip.name;
  throw UsageError("--clip: " + model.name + " has no clip '" + name + "' (it has " + names + ")");
}

int find_joint(const Model& model, const std::string& text) {
  if (const int named = model.skeleton.find(text); named >= 0) return named;
  int index = -1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, index);
  if (ec == std::errc() && ptr == end && index >= 0 && index < model.joint_count()) return index;
  return -1;
}

int require_joint(const Model& model, const std::string& option, const std::string& text) {
  const int j = find_joint(model, text);
  if (j < 0)
    throw UsageError(option + ": " + model.name + " has no joint '" + text + "' (a name, or an index from 0 to " +
                     std::to_string(model.joint_count() - 1) + ")");
  return j;
}

gpu::Skinning parse_skinning(const std::string& text) {
  if (text == "gpu") return gpu::Skinning::gpu;
  if (text == "cpu") return gpu::Skinning::cpu;
  throw UsageError("--skinning expects gpu or cpu, not '" + text + "'");
}

SkinningMethod parse_method(const std::string& text) {
  const auto method = parse_skinning_method(text);
  if (!method) throw UsageError("--method expects " + skinning_method_names() + ", not '" + text + "'");
  return *method;
}

float parse_cor_sigma(const std::string& text) {
  const double sigma = parse_number("--cor-sigma", text);
  if (!(sigma > 0.0)) throw UsageError("--cor-sigma expects a number > 0, not '" + text + "'");
  // Beyond the float range (checked before the conversion, which would be undefined) or rounded to 0.
  if (sigma > std::numeric_limits<float>::max() || !(static_cast<float>(sigma) > 0.0f))
    throw Error("the centres of rotation's sigma must be > 0");
  return static_cast<float>(sigma);
}

double parse_fps(const std::string& text) {
  const double fps = parse_number("--fps", text);
  if (!(fps > 0.0) || fps > 1000.0) throw UsageError("--fps " + text + " is outside (0, 1000]");
  return fps;
}

float parse_blink(const std::string& text) {
  const double amount = parse_number("--blink", text);
  if (amount < 0.0 || amount > 1.0) throw UsageError("--blink " + text + " is outside 0 (open) to 1 (closed)");
  return static_cast<float>(amount);
}

void refuse_with_script(const Options& options) {
  if (!options.has("--script")) return;
  for (const char* other : {"--frame", "--clip", "--bind"})
    if (options.has(other)) throw UsageError(std::string("--script and ") + other + " both choose the pose: give one");
}

bool is_file_option(std::string_view name) {
  for (const char* n : kFileOptions)
    if (name == n) return true;
  return false;
}

std::string& file_field(ModelRequest& r, std::string_view option) {
  if (option == "--mesh") return r.mesh;
  if (option == "--skeleton") return r.skeleton;
  if (option == "--animation") return r.animation;
  if (option == "--texture") return r.texture;
  return r.names;
}

std::vector<OptionUse> with_model_options(std::vector<OptionUse> options) {
  std::vector<OptionUse> model(std::begin(kFileOptions), std::end(kFileOptions));
  model.insert(model.end(), {"--weights", "--band"});
  options.insert(options.begin(), model.begin(), model.end());
  return options;
}

std::string model_argument_meaning() {
  return std::string(default_model_name()) +
         " (the default: the project's own), cylinder (the lab sheet's), a directory or files in the course's "
         "formats, or a skinned file assimp imports: " +
         imported_format_list();
}

}  // namespace skinlab
