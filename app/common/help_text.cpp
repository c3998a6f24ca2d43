#include "app/common/help_text.hpp"

#include <algorithm>

#include "core/names.hpp"

namespace skinlab {

namespace {

// Where the meanings start in --help: after the longest "  --name VALUE" up to this.
constexpr std::size_t kMeaningColumn = 28;

std::string as_it_is(std::string_view s) { return std::string(s); }

std::string alternative(const OptionUse& u, bool in_group, const TextStyle& style) {
  std::string s = style.name(u.name);
  if (u.row().takes_value()) s += style.plain(" ") + style.value(u.shown_value());
  if (in_group && !u.shown_default().empty()) s += style.plain(" (default " + u.shown_default() + ")");
  if (u.repeated) s += style.plain("...");
  return s;
}

}  // namespace

const TextStyle kPlainText{as_it_is, as_it_is, as_it_is};

std::string synopsis_word(const SynopsisWord& w, const TextStyle& style) {
  const bool group = w.alternatives.size() > 1;
  std::string s;
  for (const OptionUse* u : w.alternatives) s += (s.empty() ? "" : style.plain("|")) + alternative(*u, group, style);
  if (w.required) return group ? style.plain("(") + s + style.plain(")") : s;
  return style.plain("[") + s + style.plain("]");
}

std::string option_term(const OptionUse& u, const TextStyle& style) {
  std::string s = u.name == "--help" ? style.name("-h") + style.plain(", ") + style.name("--help") : style.name(u.name);
  if (u.row().takes_value()) s += style.plain(" ") + style.value(u.shown_value());
  return s;
}

std::vector<SynopsisWord> synopsis_words(const CommandHelp& c) {
  std::vector<SynopsisWord> optional, required;
  for (std::size_t i = 0; i < c.options.size(); ++i) {
    const OptionUse& u = c.options[i];
    std::vector<SynopsisWord>& into = u.required ? required : optional;
    const OptionUse* previous = i > 0 ? &c.options[i - 1] : nullptr;
    if (!u.group.empty() && previous && previous->group == u.group && previous->required == u.required)
      into.back().alternatives.push_back(&u);
    else into.push_back({{&u}, u.required});
  }
  optional.insert(optional.end(), required.begin(), required.end());
  return optional;
}

std::string usage_text(const CommandHelp& c, std::size_t width) {
  std::string out = "usage: " + c.program;
  const std::size_t indent = out.size() + 1;
  std::size_t line_start = 0;
  std::vector<std::string> words;
  if (!c.arguments.empty()) words.push_back(c.arguments);
  for (const SynopsisWord& w : synopsis_words(c)) words.push_back(synopsis_word(w, kPlainText));
  for (const std::string& w : words) {
    if (out.size() - line_start + 1 + w.size() > width && out.size() - line_start > indent) {
      out += "\n";
      line_start = out.size();
      out += std::string(indent - 1, ' ');
    }
    out += " " + w;
  }
  return out + "\n";
}

std::string as_sentence(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text.empty() || text.back() == '.' ? text : text + ".";
}

std::vector<OptionUse> with_help(std::vector<OptionUse> options) {
  if (!find_use(options, "--help")) options.emplace_back("--help");
  return options;
}

std::string option_description(const OptionUse& u, std::span<const OptionUse> all) {
  std::string s = u.shown_meaning();
  if (!u.shown_default().empty()) s += " (default: " + u.shown_default() + ")";
  std::vector<std::string_view> others;
  for (const OptionUse& o : all)
    if (!u.group.empty() && o.group == u.group && o.name != u.name) others.push_back(o.name);
  if (u.required) s += others.empty() ? " (required)" : " (required, or " + joined_names(others) + ")";
  if (u.repeated) s += " (repeatable)";
  return s;
}

std::string help_text(const CommandHelp& c) {
  std::string out = usage_text(c) + "\n" + as_sentence(c.summary) + "\n\n";
  const auto line = [&out](const std::string& left, const std::string& meaning) {
    std::string l = "  " + left;
    l += l.size() + 2 <= kMeaningColumn ? std::string(kMeaningColumn - l.size(), ' ') : "  ";
    out += l + meaning + "\n";
  };
  for (const auto& [term, meaning] : c.terms) line(term, meaning);
  for (const OptionUse& u : with_help(c.options)) line(option_term(u, kPlainText), option_description(u, c.options));
  return out;
}

}  // namespace skinlab
