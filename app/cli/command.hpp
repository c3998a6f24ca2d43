#pragma once
// One subcommand of skinlab-cli: its name, its positionals, what it does, the
// options it accepts (rows of app/common/option_table.hpp, with what this command
// says differently) and its body. The parser reads the options, and the usage
// line, --help and the manual page are written from them (app/common/help_text.hpp).
#include <string>
#include <utility>
#include <vector>

#include "app/common/help_text.hpp"
#include "app/common/option_values.hpp"
#include "app/common/options.hpp"

namespace skinlab::cli {

struct Command {
  const char* name;
  std::string arguments;  // the positionals in the usage line: "[MODEL]"
  std::string summary;    // what it does, one or two sentences
  std::vector<OptionUse> options;
  std::size_t max_positional;
  int (*run)(const Options&);
  // What the positionals are, for --help and the manual.
  std::vector<std::pair<std::string, std::string>> terms = {{"MODEL", model_argument_meaning()}};
};

// The command's usage line, --help and manual section, from its fields.
CommandHelp command_help(const Command& c);

// Each defined in its own cmd_*.cpp.
const Command& info_command();
const Command& export_command();
const Command& render_command();
const Command& inspect_command();
const Command& measure_command();
const Command& bench_command();
const Command& convert_command();
const Command& weights_command();
const Command& grade_command();

}  // namespace skinlab::cli
