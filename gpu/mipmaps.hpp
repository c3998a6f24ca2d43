#pragma once
// A texture's mipmap levels made on the CPU. glGenerateMipmap on llvmpipe draws
// each level with a blit whose shaders LLVM compiles first: 0.1 to 0.3 s before
// the viewer's first frame for a 512 x 512 texture, against about a millisecond
// for this box filter.
#include "core/model/image.hpp"

namespace skinlab::gpu {

// The next mipmap level of `level`: max(1, w / 2) x max(1, h / 2), each pixel
// the rounded mean of the 2 x 2 block at twice its coordinates (an odd last
// column or row is left out, as a box filter of GL's floor convention does;
// a side of 1 averages the pair along the other side only).
Image half_size(const Image& level);

// How many levels half_size makes of a `width` x `height` image, itself and 1 x 1
// included: 1 + floor(log2(max(width, height))).
int mip_level_count(int width, int height);

}  // namespace skinlab::gpu
