#include "app/cli/manual.hpp"

#include <algorithm>

#include "app/common/man_page.hpp"
#include "app/common/manual_sections.hpp"

namespace skinlab::cli {

namespace {

constexpr const char* kSummary =
    "Skinlab from the command line: a model's numbers, skinned meshes, pictures, "
    "measures, benchmarks, glTF, weights and the lab's grades";

CommandHelp program_line() {
  return {"skinlab-cli", "COMMAND [MODEL] [OPTIONS]", kSummary, {{"MODEL", model_argument_meaning()}}, {}};
}

}  // namespace

CommandHelp command_help(const Command& c) {
  return {std::string("skinlab-cli ") + c.name, c.arguments, c.summary, c.terms, c.options};
}

std::string program_help(std::span<const Command* const> commands) {
  std::string out = "usage: skinlab-cli COMMAND [MODEL] [OPTIONS]\n\n" + std::string(kSummary) + ".\n\ncommands:\n";
  std::size_t width = 0;
  for (const Command* c : commands) width = std::max(width, std::string(c->name).size());
  for (const Command* c : commands)
    out += "  " + std::string(c->name) + std::string(width + 2 - std::string(c->name).size(), ' ') + c->summary + "\n";
  out += "\nMODEL: " + model_argument_meaning() + "\n\n" +
         "`skinlab-cli COMMAND --help` explains COMMAND's options, one a line; `skinlab-cli --man` prints the manual "
         "page (man -l - reads it).\n";
  return out;
}

std::string program_manual(std::span<const Command* const> commands) {
  ManPage page("skinlab-cli", 1, kSummary);
  page.heading("SYNOPSIS");
  page.synopsis(program_line());
  for (const Command* c : commands) page.synopsis(command_help(*c));
  page.heading("DESCRIPTION");
  page.paragraph(
      "The headless face of Skinlab: every picture and number of the viewer, skinlab(1), without a "
      "window. Each command reads MODEL, the project's own cat when none is named. An option takes its "
      "value as the next word or after '=' (--frame=2).");
  page.item("MODEL", model_argument_meaning());
  page.heading("COMMANDS");
  for (const Command* c : commands) {
    CommandHelp help = command_help(*c);
    std::erase_if(help.terms, [](const auto& term) { return term.first == "MODEL"; });  // said above
    page.subheading(c->name);
    page.synopsis(help);
    page.paragraph(as_sentence(c->summary));
    page.options(help);
  }
  closing_sections(
      page,
      {"SKINLAB_FONT", "SKINLAB_TP_CAT", "SKINLAB_IMPORTER", "SKINLAB_IMPORT_MEMORY_MB", "SKINLAB_IMPORT_CPU_SECONDS",
       "SKINLAB_LAB_PROJECT", "SKINLAB_LAB_BUILD_ROOT", "SKINLAB_LAB_CPU_SECONDS"},
      "0 on success; 2 for bad usage or bad input, with one line on stderr naming the file and the line "
      "where there is one, and no output file left behind (for grade, a lab folder that does not build); "
      "1 from grade when a question does not pass.",
      "skinlab(1); docs/cli.md and docs/lab.md in the source.", true);
  return page.text();
}

}  // namespace skinlab::cli
