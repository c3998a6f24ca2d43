#pragma once
// The course's .names: one joint name a line, in skeleton order; '#' starts a comment
// line. Throws skinlab::Error naming the file and line at fault.
#include <string>
#include <vector>

namespace skinlab {

// One name per joint, trimmed; empty or repeated names are errors.
std::vector<std::string> read_course_names(const std::string& path, int joint_count);

}  // namespace skinlab
