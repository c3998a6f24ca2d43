#pragma once
// The course's .animations: "# frame k" blocks of one "x y z qx qy qz qw" line per
// joint, local frames; "# fps N" sets the rate. Other '#' lines are comments. Throws
// skinlab::Error naming the file and line at fault and returns nothing partial.
#include <string>

#include "core/model/clip.hpp"

namespace skinlab {

// One clip of `joint_count` joints named `name`. Frame blocks must each hold one
// line per joint; without "# frame" headers the line count must be a multiple of
// the joint count. "# fps N" sets the rate, otherwise `default_fps`: the course's
// cat has no rate in its file, and 30 fps plays its 299 frames in 9.9 s with a
// median joint turn of 2.4 degrees a frame (73 degrees/s), a natural pace.
// Quaternions are normalized (the course's animation has norms from 0.11 to 1.22); their
// signs are kept as written, since interpolation takes the short way anyway.
Clip read_course_animation(const std::string& path, int joint_count, const std::string& name,
                           float default_fps = 30.0f);

}  // namespace skinlab
