#pragma once
// What skinlab-cli says of itself: its --help (the commands in a list), each
// command's help, and its manual page, all from the commands' own fields.
#include <span>
#include <string>

#include "app/cli/command.hpp"

namespace skinlab::cli {

// `skinlab-cli --help`: the usage, every command with its summary, MODEL.
std::string program_help(std::span<const Command* const> commands);

// `skinlab-cli --man`: the manual page in roff, skinlab-cli(1).
std::string program_manual(std::span<const Command* const> commands);

}  // namespace skinlab::cli
