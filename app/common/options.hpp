#pragma once
// The command-line vocabulary of skinlab-cli and the viewer: one table of option
// names (each with one meaning, taking a value or not), one parser splitting a
// command line into options and positional arguments, and the values read back
// by name. The meanings shared by both programs (numbers, --size, --show, a
// joint, --skinning, --method, ...) are in option_values.hpp.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/common/usage_error.hpp"
#include "core/io/model_loader.hpp"

namespace skinlab {

// One argument of a command line, in order: an option with its value ("" for a
// flag), or a positional argument (empty name).
struct Argument {
  std::string name;
  std::string value;
  bool positional() const { return name.empty(); }
};

// Splits `args` into options and positionals, accepting only the options of the
// table named in `allowed` (with their leading "--"). A value follows its option
// or is joined to it by '='. Messages start with `context` ("render: "; "" for
// the viewer): unknown option (with `help`, e.g. " (try skinlab --help)"), a
// value missing, a value given to a flag. Throws UsageError.
std::vector<Argument> split_arguments(const std::string& context, const std::vector<std::string>& args,
                                      const std::vector<std::string>& allowed, const std::string& help = "");

struct Options {
  std::string context;                  // the start of every message, "render: " or ""
  std::vector<std::string> positional;  // MODEL (and bench's target)
  std::unordered_map<std::string, std::string> values;  // "--frame" -> "2" (the first, if repeated)
  // Every value of an option the command takes more than once ("--clip..." in its list).
  std::unordered_map<std::string, std::vector<std::string>> repeated;

  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  // Adds an option; UsageError when it was given already.
  void set(const std::string& name, const std::string& value);
  // A finite number; UsageError naming the option otherwise.
  double number(const std::string& name, double fallback) const;
  double required_number(const std::string& name) const;
  int integer(const std::string& name, int fallback) const;
  std::string required(const std::string& name) const;

  // skinlab-cli's model: positional[0] (default_model_name() without one, or the
  // files alone when --mesh or --skeleton name them), the file options, --weights, --band.
  ModelRequest model_request() const;
};

// The command line of a skinlab-cli subcommand (argv[2..]): options once each (or,
// listed as "--clip..." in `allowed`, any number of times), at most `max_positional`
// positionals. Throws UsageError.
Options parse_options(const std::string& command, const std::vector<std::string>& args,
                      const std::vector<std::string>& allowed, std::size_t max_positional);

}  // namespace skinlab
