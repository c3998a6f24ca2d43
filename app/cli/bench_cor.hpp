#pragma once
// `skinlab-cli bench cor`: how long the centres of rotation take to precompute
// (core/skin/centres_of_rotation.hpp) for the cylinder, the course's cat and the
// project's cat, on 2 threads and on all of the machine's; --large adds that cat
// subdivided to 27k and 108k vertices (the weight grid's case; about a minute).
#include <string>

#include "app/common/options.hpp"

namespace skinlab::cli {

// `course_cat`: the course's cat directory, or empty when it is not here.
int bench_cor(const Options& o, const std::string& course_cat);

}  // namespace skinlab::cli
