#include "app/common/man_page.hpp"

#ifndef SKINLAB_VERSION
#define SKINLAB_VERSION "0"
#endif

namespace skinlab {

namespace {

std::string bold(std::string_view s) { return "\\fB" + roff_escaped(s) + "\\fR"; }
std::string italic(std::string_view s) { return "\\fI" + roff_escaped(s) + "\\fR"; }
// The pieces between names and values: a space that never breaks (a synopsis's
// word stays on one line), "..." that never ends a sentence (no double space after it).
std::string joining(std::string_view s) {
  std::string out;
  for (const char c : roff_escaped(s)) out += c == ' ' ? std::string("\\ ") : std::string(1, c);
  if (out.size() >= 3 && out.compare(out.size() - 3, 3, "...") == 0) out += "\\&";
  return out;
}

const TextStyle kRoff{bold, italic, joining};

}  // namespace

std::string roff_escaped(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

ManPage::ManPage(std::string_view name, int section, std::string_view summary) {
  std::string upper(name);
  for (char& c : upper) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  text_ = ".TH " + roff_escaped(upper) + " " + std::to_string(section) + " \"\" \"" + skinlab_version() +
          "\" \"User Commands\"\n";
  heading("NAME");
  text_ += roff_escaped(name) + " \\- " + roff_escaped(summary) + "\n";
}

void ManPage::heading(std::string_view title) { text_ += ".SH \"" + roff_escaped(title) + "\"\n"; }

void ManPage::subheading(std::string_view title) { text_ += ".SS \"" + roff_escaped(title) + "\"\n"; }

void ManPage::paragraph(std::string_view text) { text_ += ".PP\n" + roff_escaped(text) + "\n"; }

void ManPage::item(std::string_view term, std::string_view text) {
  text_ += ".TP\n" + bold(term) + "\n" + roff_escaped(text) + "\n";
}

void ManPage::synopsis(const CommandHelp& c) {
  // Not hyphenated, ragged right: a long synopsis breaks between words only.
  // (Appended piece by piece: GCC 12 warns, wrongly, of "literal" + std::string&& here.)
  text_.append(".PP\n.nh\n.ad l\n").append(bold(c.program));
  if (!c.arguments.empty()) text_.append(" ").append(roff_escaped(c.arguments));
  for (const SynopsisWord& w : synopsis_words(c)) text_.append("\n").append(synopsis_word(w, kRoff));
  text_ += "\n.ad\n.hy\n";
}

void ManPage::options(const CommandHelp& c) {
  for (const auto& [term, meaning] : c.terms) text_ += ".TP\n" + italic(term) + "\n" + roff_escaped(meaning) + "\n";
  for (const OptionUse& u : with_help(c.options))
    text_ += ".TP\n" + option_term(u, kRoff) + "\n" + roff_escaped(option_description(u, c.options)) + "\n";
}

const char* skinlab_version() { return "skinlab " SKINLAB_VERSION; }

}  // namespace skinlab
