#include "app/viewer/joint_filter.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace skinlab::viewer {

bool joint_matches(std::string_view name, int index, std::string_view filter) {
  const std::size_t first = filter.find_first_not_of(' '), last = filter.find_last_not_of(' ');
  if (first == std::string_view::npos) return true;
  filter = filter.substr(first, last - first + 1);
  int number = -1;
  const auto [end, error] = std::from_chars(filter.data(), filter.data() + filter.size(), number);
  if (error == std::errc() && end == filter.data() + filter.size() && number == index) return true;
  const auto lower_equal = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  };
  return std::search(name.begin(), name.end(), filter.begin(), filter.end(), lower_equal) != name.end();
}

}  // namespace skinlab::viewer
