#pragma once
// The one error type of the library: a message meant for the user, already
// naming the file and line (or the option) it is about.
#include <stdexcept>
#include <string>

namespace skinlab {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "file:line: message", the form every loader reports in.
inline Error file_error(const std::string& file, long line, const std::string& message) {
  return Error(file + ":" + std::to_string(line) + ": " + message);
}

}  // namespace skinlab
