#include "app/viewer/viewer_manual.hpp"

#include "app/common/man_page.hpp"
#include "app/common/manual_sections.hpp"
#include "app/viewer/shortcuts.hpp"
#include "app/viewer/viewer_args.hpp"

namespace skinlab::viewer {

std::string viewer_manual() {
  const CommandHelp help = viewer_help();
  ManPage page("skinlab", 1, "the Skinlab viewer: skeletal skinning, live");
  page.heading("SYNOPSIS");
  page.synopsis(help);
  page.heading("DESCRIPTION");
  page.paragraph(as_sentence(help.summary));
  page.heading("OPTIONS");
  page.options(help);
  page.heading("KEYS AND MOUSE");
  page.paragraph("As the help overlay (F1 or ?) lists them:");
  for (const Shortcut& s : shortcuts())
    if (*s.keys != '\0') page.item(s.keys, s.does);
  closing_sections(page, {"SKINLAB_IMPORTER", "SKINLAB_TRACE_START"},
                   "0 when the window is closed (or after --frames N); 2 for bad usage or a model that cannot be "
                   "read, with one line on stderr naming the file and the line where there is one, or when there "
                   "is no display.",
                   "skinlab-cli(1); docs/viewer.md in the source.");
  return page.text();
}

}  // namespace skinlab::viewer
