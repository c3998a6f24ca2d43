#pragma once
// An option as one command takes it: a row of the option table (option_table.hpp)
// by name, with what this command says differently (its own placeholder, meaning or
// default), whether it must be given or may be repeated, and the alternatives it
// stands among in the usage line. A command's list of these is what its parser
// accepts (options.hpp) and what its usage line, --help and manual page say
// (help_text.hpp), in the list's order.
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/common/option_table.hpp"

namespace skinlab {

struct OptionUse {
  std::string name;     // "--out"
  std::string value;    // this command's placeholder ("FILE.obj"); empty: the table's
  std::string meaning;  // this command's meaning; empty: the table's
  // This command's default ("gpu"), "" for none; nothing: the table's.
  std::optional<std::string> default_value;
  bool required = false;  // the command refuses to run without it
  bool repeated = false;  // may be given any number of times
  // Options of one group, listed one after the other, are alternatives: one bracket
  // in the usage line, "[--frame F (default 0)|--time T|--bind]" ("(A|B)" when
  // required), the group's first default shown as what none of them gives.
  std::string group;

  // "--clip..." is --clip, repeated.
  OptionUse(const char* name_or_repeated);
  OptionUse(std::string name_or_repeated) : OptionUse(name_or_repeated.c_str()) {}

  OptionUse with_value(std::string placeholder) &&;
  OptionUse with_meaning(std::string text) &&;
  OptionUse with_default(std::string value) &&;
  OptionUse as_required() &&;
  OptionUse in_group(std::string name) &&;

  // The table's row for the name; std::logic_error for a name not in the table (a
  // command listing an option that does not exist: a mistake of the program's).
  const OptionRow& row() const;
  // What this command says, or else the table.
  const std::string& shown_value() const;
  const std::string& shown_meaning() const;
  const std::string& shown_default() const;
};

// The use of `name` in `uses`, or nullptr.
const OptionUse* find_use(std::span<const OptionUse> uses, std::string_view name);
// The same, to change what one command says of it; std::logic_error when absent.
OptionUse& use_in(std::vector<OptionUse>& uses, std::string_view name);

// The lists one after the other: a command's list from its parts.
std::vector<OptionUse> option_list(std::initializer_list<std::vector<OptionUse>> parts);

}  // namespace skinlab
