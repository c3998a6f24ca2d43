#pragma once
// An enumeration's names as one table of (value, name) pairs, read both ways: what
// parse_* and to_string of easing, loop modes and cylinder weights share.
#include <cstddef>
#include <optional>
#include <string_view>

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

}  // namespace skinlab
