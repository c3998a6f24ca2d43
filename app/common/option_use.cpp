#include "app/common/option_use.hpp"

#include <stdexcept>

namespace skinlab {

OptionUse::OptionUse(const char* name_or_repeated) : name(name_or_repeated) {
  if (name.size() > 3 && name.compare(name.size() - 3, 3, "...") == 0) {
    name.resize(name.size() - 3);
    repeated = true;
  }
}

OptionUse OptionUse::with_value(std::string placeholder) && {
  value = std::move(placeholder);
  return std::move(*this);
}

OptionUse OptionUse::with_meaning(std::string text) && {
  meaning = std::move(text);
  return std::move(*this);
}

OptionUse OptionUse::with_default(std::string v) && {
  default_value = std::move(v);
  return std::move(*this);
}

OptionUse OptionUse::as_required() && {
  required = true;
  return std::move(*this);
}

OptionUse OptionUse::in_group(std::string g) && {
  group = std::move(g);
  return std::move(*this);
}

const OptionRow& OptionUse::row() const {
  const OptionRow* r = find_option(name);
  if (!r) throw std::logic_error("option " + name + " is in a command's list but not in the option table");
  return *r;
}

const std::string& OptionUse::shown_value() const { return value.empty() ? row().value : value; }
const std::string& OptionUse::shown_meaning() const { return meaning.empty() ? row().meaning : meaning; }
const std::string& OptionUse::shown_default() const { return default_value ? *default_value : row().default_value; }

const OptionUse* find_use(std::span<const OptionUse> uses, std::string_view name) {
  for (const OptionUse& u : uses)
    if (u.name == name) return &u;
  return nullptr;
}

OptionUse& use_in(std::vector<OptionUse>& uses, std::string_view name) {
  for (OptionUse& u : uses)
    if (u.name == name) return u;
  throw std::logic_error("option " + std::string(name) + " is not in the command's list");
}

std::vector<OptionUse> option_list(std::initializer_list<std::vector<OptionUse>> parts) {
  std::vector<OptionUse> out;
  for (const std::vector<OptionUse>& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace skinlab
