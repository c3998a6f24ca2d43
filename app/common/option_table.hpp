#pragma once
// The one table of the options of skinlab-cli and the viewer: each option's name,
// its value's placeholder (none: a flag, which takes no value), what it means in
// one line, and its default. The parser reads it (options.hpp: whether an option
// takes a value), and every usage line, --help and manual page is written from it
// (help_text.hpp, man_page.hpp), so that what the programs accept and what they
// explain cannot differ. A new option is one row here, then a name in the lists of
// the commands that take it (app/cli/cmd_*.cpp, app/viewer/viewer_args.cpp).
#include <string>
#include <string_view>
#include <vector>

namespace skinlab {

struct OptionRow {
  std::string name;           // "--frame"
  std::string value;          // its value's placeholder, "F"; empty for a flag
  std::string meaning;        // one line, lower case, no full stop at its end
  std::string default_value;  // what the option is when not given ("lbs"); empty: none, or the meaning says
  bool takes_value() const { return !value.empty(); }
};

// Every option, in the order of the table's sections (the model, the pose, how it
// is drawn, the outputs, the viewer's own, the programs' own).
const std::vector<OptionRow>& option_table();

// The row of `name` ("--frame"), or nullptr.
const OptionRow* find_option(std::string_view name);

}  // namespace skinlab
