// The course's .animations (core/io/course_animation.hpp): frame blocks, "# fps".
#include "core/io/course_animation.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skinlab::fuzz::input_file(data, size, "input.animations");
  // The joint counts of the seeds: the cylinder, the project's cat, the course's cat.
  for (const int joints : {3, 37, 39})
    skinlab::fuzz::expect_value_or_error(path, [&] { skinlab::read_course_animation(path, joints, "fuzz"); });
  return 0;
}
