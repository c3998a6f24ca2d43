#pragma once
// Command-line options shared by every subcommand: one table of names and
// meanings, so a flag moves from `export` to `render` unchanged.
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/io/model_loader.hpp"

namespace skinlab::cli {

// Bad usage: reported on one line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string command;
  std::vector<std::string> positional;  // MODEL (and bench's target)
  std::unordered_map<std::string, std::string> values;  // "--frame" -> "2" (the first, if repeated)
  // Every value of an option the command takes more than once ("--clip..." in its list).
  std::unordered_map<std::string, std::vector<std::string>> repeated;

  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  // A finite number; UsageError naming the option otherwise.
  double number(const std::string& name, double fallback) const;
  double required_number(const std::string& name) const;
  int integer(const std::string& name, int fallback) const;
  std::string required(const std::string& name) const;

  // What the MODEL argument and the file options ask for.
  ModelRequest model_request() const;
};

// Parses argv[2..] for `command`, accepting only the options in `allowed`
// (names with their leading "--"; "--clip..." for one that may be given more than
// once). Throws UsageError.
Options parse_options(const std::string& command, const std::vector<std::string>& args,
                      const std::vector<std::string>& allowed, std::size_t max_positional);

// The model when the command line names none.
const char* default_model_name();

}  // namespace skinlab::cli
