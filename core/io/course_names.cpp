#include "core/io/course_names.hpp"

#include <string_view>
#include <unordered_set>

#include "core/io/line_reader.hpp"

namespace skinlab {

std::vector<std::string> read_course_names(const std::string& path, int joint_count) {
  const std::string text = read_text_file(path);
  std::vector<std::string> names;
  std::unordered_set<std::string> seen;
  LineReader r(path, text);
  while (r.next()) {
    std::string_view rest;
    const std::string_view word = first_word(r.line(), rest);
    if (!word.empty() && word[0] == '#') continue;
    std::string_view name = r.line();
    while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
    if (name.empty()) throw r.error("empty joint name");
    if (static_cast<int>(names.size()) == joint_count)
      throw r.error("more names than the skeleton's " + std::to_string(joint_count) + " joints");
    if (!seen.insert(std::string(name)).second) throw r.error("joint name '" + std::string(name) + "' given twice");
    names.emplace_back(name);
  }
  if (static_cast<int>(names.size()) != joint_count)
    throw file_error(
        path, r.number(),
        std::to_string(names.size()) + " names for the skeleton's " + std::to_string(joint_count) + " joints");
  return names;
}

}  // namespace skinlab
