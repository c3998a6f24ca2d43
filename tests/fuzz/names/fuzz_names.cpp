// The course's .names (core/io/course_names.hpp): one joint name a line.
#include "core/io/course_names.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skinlab::fuzz::input_file(data, size, "input.names");
  for (const int joints : {3, 37, 39})
    skinlab::fuzz::expect_value_or_error(path, [&] { skinlab::read_course_names(path, joints); });
  return 0;
}
