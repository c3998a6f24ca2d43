#include "app/common/options.hpp"

#include <algorithm>

#include "app/common/computed_weights.hpp"
#include "app/common/option_values.hpp"

namespace skinlab {

namespace {

struct OptionSpec {
  const char* name;
  bool takes_value;
};

// Every option of skinlab-cli and of the viewer, with one meaning each.
constexpr OptionSpec kOptions[] = {
    // The model: MODEL's files one by one, the cylinder's weights.
    {"--mesh", true}, {"--skeleton", true}, {"--animation", true}, {"--texture", true}, {"--names", true},
    {"--weights", true}, {"--band", true},
    // The pose.
    {"--frame", true}, {"--clip", true}, {"--time", true}, {"--clip-end", true}, {"--bind", false}, {"--blink", true},
    {"--script", true}, {"--fps", true},
    // How it is drawn.
    {"--skinning", true}, {"--method", true}, {"--cor-sigma", true}, {"--size", true}, {"--show", true}, {"--heat", true},
    // skinlab-cli's outputs and subjects.
    {"--out", true}, {"--json", false}, {"--joint", true}, {"--vertex", true}, {"--model", true},
    {"--vertices", true}, {"--over-clip", false}, {"--large", false}, {"--candidates", false}, {"--csv", true}, {"--plot", true},
    // The viewer's own.
    {"--frames", true}, {"--screenshot", true}, {"--lesson", true}, {"--select", true},
    {"--auto-blink", true}, {"--split", false}, {"--split-methods", true}, {"--split-weights", true},
    {"--print-frames", false}, {"--min-frame-ms", true}, {"--help", false},
    // skinlab-cli render's camera, and the outputs' report.
    {"--view", true}, {"--focus", true}, {"--zoom", true}, {"--quiet", false},
    // skinlab-cli grade's lab folder and questions (docs/lab.md).
    {"--lab", true}, {"--question", true},
};

const OptionSpec* find_spec(const std::string& name) {
  for (const OptionSpec& s : kOptions)
    if (name == s.name) return &s;
  return nullptr;
}

// `name` is in `allowed`, plainly or as "NAME..." (an option that may be repeated).
bool allows(const std::vector<std::string>& allowed, const std::string& name) {
  for (const std::string& n : allowed)
    if (n == name || n == name + "...") return true;
  return false;
}

// The Levenshtein distance between two option names (insertions, deletions and
// substitutions of one character each).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// " (did you mean --show?)" for the allowed option nearest `name`, when it is
// near enough to be a slip (at most a third of its letters, and at least 2, away).
std::string nearest_hint(const std::string& name, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const OptionSpec& s : kOptions) {
    if (!allows(allowed, s.name)) continue;
    const std::size_t d = edit_distance(name, s.name);
    if (d < best_distance) {
      best_distance = d;
      best = s.name;
    }
  }
  return best.empty() ? std::string() : " (did you mean " + best + "?)";
}

bool repeatable(const std::vector<std::string>& allowed, const std::string& name) {
  for (const std::string& n : allowed)
    if (n == name + "...") return true;
  return false;
}

}  // namespace

std::vector<Argument> split_arguments(const std::string& context, const std::vector<std::string>& args,
                                      const std::vector<std::string>& allowed, const std::string& help) {
  std::vector<Argument> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() <= 2 || a.compare(0, 2, "--") != 0) {
      out.push_back({"", a});
      continue;
    }
    const auto eq = a.find('=');
    const bool inline_value = eq != std::string::npos;
    Argument arg{inline_value ? a.substr(0, eq) : a, inline_value ? a.substr(eq + 1) : ""};
    const OptionSpec* spec = find_spec(arg.name);
    if (!spec || !allows(allowed, arg.name))
      throw UsageError(context + "unknown option " + arg.name + nearest_hint(arg.name, allowed) + help);
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= args.size()) throw UsageError(context + arg.name + " needs a value");
      arg.value = args[++i];
    } else if (!spec->takes_value && inline_value) {
      throw UsageError(context + arg.name + " takes no value");
    }
    out.push_back(std::move(arg));
  }
  return out;
}

std::string Options::get(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

void Options::set(const std::string& name, const std::string& value) {
  if (!values.emplace(name, value).second) throw UsageError(context + name + " given twice");
}

std::string Options::required(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw UsageError(context + name + " is required");
  return it->second;
}

double Options::number(const std::string& name, double fallback) const {
  return has(name) ? parse_number(name, get(name)) : fallback;
}

double Options::required_number(const std::string& name) const { return parse_number(name, required(name)); }

int Options::integer(const std::string& name, int fallback) const {
  return has(name) ? parse_integer(name, get(name)) : fallback;
}

ModelRequest Options::model_request() const {
  ModelRequest r;
  r.model = positional.empty() ? default_model_name() : positional[0];
  for (const char* n : kFileOptions) file_field(r, n) = get(n);
  // Files named one by one, without MODEL: they are the model.
  if (positional.empty() && (has("--mesh") || has("--skeleton"))) r.model.clear();
  // --weights: the cylinder's band and mode, or the weights computed on load.
  const WeightsChoice weights = parse_weights_choice(get("--weights", "own"));
  if (has("--band") && r.model != "cylinder")
    throw UsageError(context + "--band is the width of the cylinder's smooth band: " +
                     (r.model.empty() ? std::string("this model") : r.model) + " has none");
  r.cylinder.band = static_cast<float>(number("--band", r.cylinder.band));
  apply_weights_choice(r, weights);
  return r;
}

Options parse_options(const std::string& command, const std::vector<std::string>& args,
                      const std::vector<std::string>& allowed, std::size_t max_positional) {
  Options o;
  o.context = command + ": ";
  for (Argument& a : split_arguments(o.context, args, allowed)) {
    if (!a.positional() && repeatable(allowed, a.name)) {
      o.values.emplace(a.name, a.value);  // the first, for has() and get()
      o.repeated[a.name].push_back(a.value);
    } else if (!a.positional()) {
      o.set(a.name, a.value);
    } else {
      if (o.positional.size() >= max_positional) throw UsageError(o.context + "unexpected argument '" + a.value + "'");
      o.positional.push_back(std::move(a.value));
    }
  }
  return o;
}

}  // namespace skinlab
