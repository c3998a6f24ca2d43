#include "app/viewer/typed_path.hpp"

#include <filesystem>

namespace skinlab::viewer {

namespace fs = std::filesystem;

std::string resolve_typed_path(std::string_view typed, const std::string& folder, const std::string& home) {
  constexpr std::string_view kBlanks = " \t\r\n";
  const std::size_t begin = typed.find_first_not_of(kBlanks);
  if (begin == std::string_view::npos) return "";
  typed = typed.substr(begin, typed.find_last_not_of(kBlanks) + 1 - begin);
  if (!home.empty() && typed[0] == '~' && (typed.size() == 1 || typed[1] == '/')) {
    const std::size_t name = typed.find_first_not_of('/', 1);  // what follows "~/", however many slashes
    return name == std::string_view::npos ? home : (fs::path(home) / typed.substr(name)).string();
  }
  // An absolute path replaces the folder (std::filesystem's operator/ does so).
  return (fs::path(folder) / typed).string();
}

}  // namespace skinlab::viewer
