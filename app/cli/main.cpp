// skinlab-cli: the headless face of Skinlab. Each subcommand lives in cmd_*.cpp.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/cli/command.hpp"
#include "app/cli/manual.hpp"
#include "core/error.hpp"

using namespace skinlab;
using namespace skinlab::cli;

namespace {

const std::vector<const Command*>& commands() {
  static const std::vector<const Command*> list = {
      &info_command(),  &export_command(),  &render_command(),  &inspect_command(), &measure_command(),
      &bench_command(), &convert_command(), &weights_command(), &grade_command(),
  };
  return list;
}

// `skinlab-cli COMMAND ... --help` (or -h), wherever it stands: the command's help, exit 0.
bool asks_for_help(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(program_help(commands()).c_str(), stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::fputs(program_help(commands()).c_str(), stdout);
    return 0;
  }
  if (name == "--man") {
    std::fputs(program_manual(commands()).c_str(), stdout);
    return 0;
  }
  for (const Command* c : commands()) {
    if (name != c->name) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (asks_for_help(args)) {
      std::fputs(help_text(command_help(*c)).c_str(), stdout);
      return 0;
    }
    try {
      const Options options = parse_options(name, args, c->options, c->max_positional);
      return c->run(options);
    } catch (const UsageError& e) {
      std::fprintf(stderr, "skinlab-cli: %s\n", e.what());
    } catch (const Error& e) {
      std::fprintf(stderr, "skinlab-cli: %s\n", e.what());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skinlab-cli: %s: %s\n", name.c_str(), e.what());
    }
    return 2;
  }
  std::fprintf(stderr, "skinlab-cli: unknown command '%s' (try skinlab-cli --help)\n", name.c_str());
  return 2;
}
