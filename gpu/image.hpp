#pragma once
// gpu's names for the runtime's Image (core/model/image.hpp): textures going up,
// frames read back. Files are core/io/image_file.hpp's.
#include "core/model/image.hpp"

namespace skinlab::gpu {

using skinlab::count_differing_pixels;
using skinlab::Image;

}  // namespace skinlab::gpu
