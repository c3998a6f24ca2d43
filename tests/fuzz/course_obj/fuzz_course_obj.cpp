// The course's OBJ with its sk lines (core/io/course_obj.hpp): tinyobjloader behind
// the project's own scan of every line, face index and count.
#include "core/io/course_obj.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skinlab::fuzz::input_file(data, size, "input.obj");
  // 39 joints: the course's cat's (the project's cat has 37, the cylinder 3).
  skinlab::fuzz::expect_value_or_error(path, [&] { skinlab::read_course_obj(path, 39); });
  return 0;
}
