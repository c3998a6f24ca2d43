#include "app/cli/options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace skinlab::cli {

namespace {

struct OptionSpec {
  const char* name;
  bool takes_value;
};

// Every option of every subcommand, with one meaning each.
constexpr OptionSpec kOptions[] = {
    {"--frame", true},    {"--clip", true},      {"--time", true},     {"--weights", true},
    {"--band", true},     {"--skinning", true},  {"--method", true},   {"--out", true},
    {"--size", true},     {"--show", true},      {"--heat", true},     {"--blink", true},
    {"--script", true},   {"--fps", true},       {"--mesh", true},     {"--skeleton", true},
    {"--animation", true}, {"--texture", true},  {"--names", true},    {"--joint", true},
    {"--vertex", true},   {"--model", true},     {"--bind", false},    {"--json", false},
    {"--vertices", true}, {"--clip-end", true},
};

const OptionSpec* find_spec(const std::string& name) {
  for (const OptionSpec& s : kOptions)
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace

// The project's own cat (assets/cat), the model a newcomer meets.
const char* default_model_name() { return "cat"; }

std::string Options::get(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

std::string Options::required(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw UsageError(command + ": " + name + " is required");
  return it->second;
}

static double parse_number(const std::string& name, const std::string& text) {
  double x = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec != std::errc() || ptr != end || !std::isfinite(x))
    throw UsageError(name + " expects a finite number, not '" + text + "'");
  return x;
}

double Options::number(const std::string& name, double fallback) const {
  return has(name) ? parse_number(name, get(name)) : fallback;
}

double Options::required_number(const std::string& name) const {
  return parse_number(name, required(name));
}

int Options::integer(const std::string& name, int fallback) const {
  if (!has(name)) return fallback;
  const std::string text = get(name);
  int x = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw UsageError(name + " expects an integer, not '" + text + "'");
  return x;
}

ModelRequest Options::model_request() const {
  ModelRequest r;
  r.model = positional.empty() ? default_model_name() : positional[0];
  r.mesh = get("--mesh");
  r.skeleton = get("--skeleton");
  r.animation = get("--animation");
  r.texture = get("--texture");
  r.names = get("--names");
  // Files named one by one, without MODEL: they are the model.
  if (positional.empty() && (has("--mesh") || has("--skeleton"))) r.model.clear();
  if (has("--weights")) {
    try {
      r.cylinder.weights = parse_cylinder_weights(get("--weights"));
    } catch (const std::exception& e) {
      throw UsageError(std::string("--weights: ") + e.what());
    }
  }
  r.cylinder.band = static_cast<float>(number("--band", r.cylinder.band));
  return r;
}

Options parse_options(const std::string& command, const std::vector<std::string>& args,
                      const std::vector<std::string>& allowed, std::size_t max_positional) {
  Options o;
  o.command = command;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a, value;
      const auto eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      const OptionSpec* spec = find_spec(name);
      bool ok = spec != nullptr, repeatable = false;
      if (ok) {
        ok = false;
        for (const std::string& n : allowed) {
          ok = ok || n == name || n == name + "...";
          repeatable = repeatable || n == name + "...";
        }
      }
      if (!ok) throw UsageError(command + ": unknown option " + name);
      if (o.values.count(name) && !repeatable) throw UsageError(command + ": " + name + " given twice");
      if (spec->takes_value) {
        if (!inline_value) {
          if (i + 1 >= args.size()) throw UsageError(command + ": " + name + " needs a value");
          value = args[++i];
        }
      } else if (inline_value) {
        throw UsageError(command + ": " + name + " takes no value");
      }
      o.values.emplace(name, value);
      if (repeatable) o.repeated[name].push_back(value);
    } else {
      if (o.positional.size() >= max_positional) throw UsageError(command + ": unexpected argument '" + a + "'");
      o.positional.push_back(a);
    }
  }
  return o;
}

}  // namespace skinlab::cli
