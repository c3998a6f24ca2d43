// The course's .skeleton (core/io/course_skeleton.hpp): parents and bind frames.
#include "core/io/course_skeleton.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skinlab::fuzz::input_file(data, size, "input.skeleton");
  skinlab::fuzz::expect_value_or_error(path, [&] { skinlab::read_course_skeleton(path); });
  return 0;
}
