#pragma once
// A manual page in roff with the man(7) macros, as man(1) and groff read it: what
// `skinlab-cli --man` and `skinlab --man` print, and the build installs as
// share/man/man1/*.1. Its synopses and options come from the same CommandHelp as
// --help (help_text.hpp).
#include <string>
#include <string_view>

#include "app/common/help_text.hpp"

namespace skinlab {

// `text` safe in roff: backslashes and hyphens escaped (so that "--frame" is typed
// back as printed), a '.' or '\'' that would begin a line guarded.
std::string roff_escaped(std::string_view text);

class ManPage {
 public:
  // .TH NAME SECTION: "skinlab-cli", 1; `summary` is the NAME section's line.
  ManPage(std::string_view name, int section, std::string_view summary);

  void heading(std::string_view title);     // .SH
  void subheading(std::string_view title);  // .SS
  void paragraph(std::string_view text);    // .PP
  // A tagged paragraph: `term` in bold, then `text`.
  void item(std::string_view term, std::string_view text);
  // The command line's synopsis: the program and option names in bold, values in italics.
  void synopsis(const CommandHelp& c);
  // The positionals' meanings, then one tagged paragraph per option, as --help lists them.
  void options(const CommandHelp& c);

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// "skinlab 0.1": the project and its version, the pages' footer.
const char* skinlab_version();

}  // namespace skinlab
