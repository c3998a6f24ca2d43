#pragma once
// One subcommand of skinlab-cli: its name, usage line, accepted options and body.
#include <string>
#include <vector>

#include "app/common/option_values.hpp"
#include "app/common/options.hpp"

namespace skinlab::cli {

struct Command {
  const char* name;
  const char* usage;
  std::vector<std::string> options;
  std::size_t max_positional;
  int (*run)(const Options&);
};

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
