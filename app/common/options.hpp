#pragma once
// The command-line parser of skinlab-cli and the viewer: a command line split into
// options and positional arguments by the command's list of options (option_use.hpp,
// rows of the one table, option_table.hpp), and the values read back by name. The
// meanings shared by both programs (numbers, --size, --show, a joint, --skinning,
// --method, ...) are in option_values.hpp.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/common/option_use.hpp"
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

// Splits `args` into options and positionals, accepting only the options in
// `allowed`. A value follows its option or is joined to it by '='. Messages start
// with `context` ("render: "; "" for the viewer): unknown option (with `help`, e.g.
// " (try skinlab --help)"), a value missing, a value given to a flag. Throws UsageError.
std::vector<Argument> split_arguments(const std::string& context, const std::vector<std::string>& args,
                                      std::span<const OptionUse> allowed, const std::string& help = "");

struct Options {
  std::string context;                                  // the start of every message, "render: " or ""
  std::vector<std::string> positional;                  // MODEL (and bench's target)
  std::unordered_map<std::string, std::string> values;  // "--frame" -> "2" (the first, if repeated)
  // Every value of an option the command takes more than once ("--clip..." in its list).
  std::unordered_map<std::string, std::vector<std::string>> repeated;
  // The defaults of the command's options, as its list (and its help) says them.
  std::unordered_map<std::string, std::string> defaults;

  // Whether the command line gave the option.
  bool has(const std::string& name) const { return values.count(name) != 0; }
  // The value given, else the command's default for it, else "".
  std::string get(const std::string& name) const;
  // The value given, else `fallback`.
  std::string get(const std::string& name, const std::string& fallback) const;
  // Adds an option; UsageError when it was given already.
  void set(const std::string& name, const std::string& value);
  // A finite number; UsageError naming the option otherwise.
  double number(const std::string& name, double fallback) const;
  // The value given or the command's default, as a number.
  double number(const std::string& name) const;
  double required_number(const std::string& name) const;
  int integer(const std::string& name, int fallback) const;
  // The value given or the command's default, as a whole number.
  int integer(const std::string& name) const;
  std::string required(const std::string& name) const;

  // skinlab-cli's model: positional[0] (default_model_name() without one, or the
  // files alone when --mesh or --skeleton name them), the file options, --weights, --band.
  ModelRequest model_request() const;
};

// The command line of a skinlab-cli subcommand (argv[2..]): the options of `allowed`,
// once each (or, repeated ones, any number of times), every required one given, at
// most `max_positional` positionals. Throws UsageError.
Options parse_options(const std::string& command, const std::vector<std::string>& args,
                      std::span<const OptionUse> allowed, std::size_t max_positional);

}  // namespace skinlab
