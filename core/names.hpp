#pragma once
// An enumeration's names as one table of (value, name) pairs, read both ways: what
// parse_* and to_string of easing, loop modes and cylinder weights share; and a
// list of names joined for a message or a usage line.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinlab {

template <class E>
struct Named {
  E value;
  const char* name;
};

// The value called `name` in `table`, or nothing.
template <class E, std::size_t N>
std::optional<E> value_named(const Named<E> (&table)[N], std::string_view name) {
  for (const Named<E>& n : table)
    if (name == n.name) return n.value;
  return std::nullopt;
}

// The name of `value` in `table`, or "?".
template <class E, std::size_t N>
const char* name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return "?";
}

// `names` in order, joined by `separator` ("lbs|dqs|cor"), or (empty) as a message
// lists them: "lbs, dqs or cor".
inline std::string joined_names(const std::vector<std::string_view>& names, std::string_view separator = {}) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += !separator.empty() ? separator : i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

// The names of `table`, in its order, joined as joined_names does.
template <class E, std::size_t N>
std::string joined_names(const Named<E> (&table)[N], std::string_view separator = {}) {
  std::vector<std::string_view> names;
  for (const Named<E>& n : table) names.push_back(n.name);
  return joined_names(names, separator);
}

}  // namespace skinlab
