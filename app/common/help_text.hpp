#pragma once
// What a program says of one of its command lines, written from its list of
// options (option_use.hpp, rows of option_table.hpp): the usage line, --help (one
// line per option), and the words of the synopsis that the manual page sets in
// roff (man_page.hpp). skinlab-cli's commands and the viewer share it.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/common/option_use.hpp"

namespace skinlab {

struct CommandHelp {
  std::string program;    // "skinlab-cli export", or "skinlab"
  std::string arguments;  // the positionals in the synopsis: "[MODEL]", "[MODEL ...]"
  std::string summary;    // what the command does: one line, lower case, no full stop
  // What each positional is, {"MODEL", "cat (the default: ...), cylinder, ..."}.
  std::vector<std::pair<std::string, std::string>> terms;
  std::vector<OptionUse> options;
};

// One word of the synopsis: an option, or a group's alternatives in one bracket.
struct SynopsisWord {
  std::vector<const OptionUse*> alternatives;
  bool required = false;  // no brackets ("(A|B)" for a group)
};

// The synopsis's words in the list's order, the required ones last.
std::vector<SynopsisWord> synopsis_words(const CommandHelp& c);

// How a synopsis is set: each piece of text passed through one of these (plain
// text: as it is; roff: names bold, values italic, every piece escaped).
struct TextStyle {
  std::string (*name)(std::string_view);   // "--out", "-h"
  std::string (*value)(std::string_view);  // "FILE.obj"
  std::string (*plain)(std::string_view);  // brackets, "(default 0)", "..."
};
extern const TextStyle kPlainText;

// A word as the usage line shows it: "[--clip C...]", "--out FILE.obj", a group
// "[--frame F (default 0)|--time T]" (its defaults say what none of them gives).
std::string synopsis_word(const SynopsisWord& w, const TextStyle& style);

// An option as --help and the manual name it: "--frame F", "-h, --help".
std::string option_term(const OptionUse& u, const TextStyle& style);

// "usage: skinlab-cli export [MODEL] [--mesh FILE] ... --out FILE.obj", wrapped at
// `width` columns between words, the next lines indented under the first argument.
std::string usage_text(const CommandHelp& c, std::size_t width = 100);

// The usage line, the summary, then one line per positional and per option (its
// name, placeholder and meaning, then "(default: X)", "(required)", "(repeatable)"),
// ending with -h, --help.
std::string help_text(const CommandHelp& c);

// An option's line in --help and the manual: the meaning and its notes; for an
// option of a required group, the others of the group in `all`.
std::string option_description(const OptionUse& u, std::span<const OptionUse> all);

// "The interactive viewer: ...." from a summary, "the interactive viewer: ...".
std::string as_sentence(std::string text);

// `options`, ending with --help unless they have it: what --help and the manual list
// (skinlab-cli reads --help before its commands' parsers).
std::vector<OptionUse> with_help(std::vector<OptionUse> options);

}  // namespace skinlab
