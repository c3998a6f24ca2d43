#pragma once
// What every fuzz target of tests/fuzz shares: the input as a file for the readers
// that take a path, and the one answer bad input may get (skinlab::Error, one line,
// naming the file). Anything else (another exception, a crash, a sanitizer report)
// is a finding: libFuzzer stops on it, and the replay driver fails.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace skinlab::fuzz {

// The bytes written to NAME in this process's own scratch folder (made on first use
// under $SKINLAB_FUZZ_SCRATCH, else $TMPDIR, else /tmp; removed at exit), the same path
// every call: the course readers take paths.
std::string input_file(const std::uint8_t* data, std::size_t size, const char* name);

// Aborts (a finding) unless `message` is one line starting with `file`.
void check_error_message(std::string_view message, std::string_view file);

// Runs read(); an Error is the expected answer to bad input and is checked to be
// one line naming `file`.
template <class Read>
void expect_value_or_error(const std::string& file, Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    check_error_message(e.what(), file);
  }
}

}  // namespace skinlab::fuzz
