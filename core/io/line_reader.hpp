#pragma once
// Line-based text files (the course's .obj sk lines, .skeleton, .animations, .names,
// and timeline scripts): a whole file in memory, walked line by line, numbers parsed
// with std::from_chars.
// Every complaint names the file and the line (skinlab::file_error).
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace skinlab {

// The whole file (read_file.hpp's checks: a regular file, within the size cap), a
// leading UTF-8 byte-order mark left out. Throws Error naming the path when it cannot be read, and a
// file_error at line 1 when it is empty. A non-empty file whose last line has no
// end-of-line is reported as truncated at that line: every file of the course
// ends with one, and a copy cut short almost always stops inside a line.
std::string read_text_file(const std::string& path);

// One line at a time, with its 1-based number; "\r\n" and "\n" both end a line.
class LineReader {
 public:
  LineReader(const std::string& path, std::string_view text) : path_(path), rest_(text) {}

  // Moves to the next line; false once the text is used up.
  bool next();
  std::string_view line() const { return line_; }
  long number() const { return number_; }
  const std::string& path() const { return path_; }
  Error error(const std::string& message) const { return file_error(path_, number_, message); }

 private:
  std::string path_;
  std::string_view rest_;
  std::string_view line_;
  long number_ = 0;
};

// The whitespace-separated fields of one line, read left to right; each parse
// failure throws the reader's error naming the field.
class Fields {
 public:
  Fields(const LineReader& reader, std::string_view text) : reader_(reader), rest_(text) {}

  // The next field, or an empty view at the end of the line.
  std::string_view token();
  bool at_end();
  // The next field as a finite number: "x" says what it is in messages.
  float real(const char* what);
  // The same check as real() without computing the value: a fast syntactic test
  // that settles plain decimals, real() for anything else (and for the message).
  void check_real(const char* what);
  long integer(const char* what);
  // Throws unless the line has no more fields: `expected` says what it should hold.
  void expect_end(const char* expected);

 private:
  std::string_view required(const char* what);
  const LineReader& reader_;
  std::string_view rest_;
};

// True when `text` is a decimal number ([+-]digits[.digits][e[+-]digits]) that is
// certainly finite as a float; false means "parse it to know".
bool is_plain_finite_number(std::string_view text);

// Parses the whole of `text` as a number; false when it is not one (NaN and
// infinities are numbers here: the caller decides).
bool parse_float(std::string_view text, float& out);
bool parse_long(std::string_view text, long& out);

// The first whitespace-separated word of a line and the rest after it.
std::string_view first_word(std::string_view line, std::string_view& rest);

}  // namespace skinlab
