#include "app/common/options.hpp"

#include <algorithm>

#include "app/common/computed_weights.hpp"
#include "app/common/option_values.hpp"
#include "core/names.hpp"

namespace skinlab {

namespace {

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
std::string nearest_hint(const std::string& name, std::span<const OptionUse> allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const OptionUse& u : allowed) {
    const std::size_t d = edit_distance(name, u.name);
    if (d < best_distance) {
      best_distance = d;
      best = u.name;
    }
  }
  return best.empty() ? std::string() : " (did you mean " + best + "?)";
}

}  // namespace

std::vector<Argument> split_arguments(const std::string& context, const std::vector<std::string>& args,
                                      std::span<const OptionUse> allowed, const std::string& help) {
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
    const OptionUse* use = find_use(allowed, arg.name);
    if (!use) throw UsageError(context + "unknown option " + arg.name + nearest_hint(arg.name, allowed) + help);
    const bool takes_value = use->row().takes_value();
    if (takes_value && !inline_value) {
      if (i + 1 >= args.size()) throw UsageError(context + arg.name + " needs a value");
      arg.value = args[++i];
    } else if (!takes_value && inline_value) {
      throw UsageError(context + arg.name + " takes no value");
    }
    out.push_back(std::move(arg));
  }
  return out;
}

std::string Options::get(const std::string& name) const {
  if (const auto it = values.find(name); it != values.end()) return it->second;
  const auto d = defaults.find(name);
  return d == defaults.end() ? std::string() : d->second;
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

double Options::number(const std::string& name) const { return parse_number(name, get(name)); }

double Options::required_number(const std::string& name) const { return parse_number(name, required(name)); }

int Options::integer(const std::string& name, int fallback) const {
  return has(name) ? parse_integer(name, get(name)) : fallback;
}

int Options::integer(const std::string& name) const { return parse_integer(name, get(name)); }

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
                      std::span<const OptionUse> allowed, std::size_t max_positional) {
  Options o;
  o.context = command + ": ";
  for (const OptionUse& u : allowed)
    if (const std::string& d = u.shown_default(); !d.empty()) o.defaults.emplace(u.name, d);
  for (Argument& a : split_arguments(o.context, args, allowed)) {
    if (!a.positional() && find_use(allowed, a.name)->repeated) {
      o.values.emplace(a.name, a.value);  // the first, for has() and get()
      o.repeated[a.name].push_back(a.value);
    } else if (!a.positional()) {
      o.set(a.name, a.value);
    } else {
      if (o.positional.size() >= max_positional) throw UsageError(o.context + "unexpected argument '" + a.value + "'");
      o.positional.push_back(std::move(a.value));
    }
  }
  // A required option must be given; of a required group, one of its options at least.
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    const OptionUse& u = allowed[i];
    if (!u.required) continue;
    if (u.group.empty()) {
      o.required(u.name);
      continue;
    }
    if (i > 0 && allowed[i - 1].group == u.group) continue;  // the group's first says it
    std::vector<std::string_view> names;
    bool given = false;
    for (std::size_t k = i; k < allowed.size() && allowed[k].group == u.group; ++k) {
      names.push_back(allowed[k].name);
      given = given || o.has(allowed[k].name);
    }
    if (!given) throw UsageError(o.context + "give one of " + joined_names(names));
  }
  return o;
}

}  // namespace skinlab
