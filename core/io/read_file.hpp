#pragma once
// Reading a whole input file, checked before anything is allocated: it must be a
// regular file (a directory, a device or a /proc file is refused by name) no larger
// than a cap, and it is read to its end with every error reported with the system's
// reason. Every reader of the project's own formats starts here.
#include <cstddef>
#include <string>
#include <string_view>

namespace skinlab {

// The default cap: far above any model text the project reads (the course's cat.obj
// is 1 MB), far below what would exhaust memory.
inline constexpr std::size_t kMaxInputBytes = std::size_t(256) << 20;

// The file's bytes. Throws Error "PATH: is a directory, not a WHAT", "PATH: is not a
// regular file ...", "PATH: is N MB, over the M MB a WHAT may be", or "PATH: cannot
// open the WHAT: REASON" (`what` names the kind of file: "script", "text file").
std::string read_file(const std::string& path, const char* what, std::size_t max_bytes = kMaxInputBytes);

// `text` without a leading UTF-8 byte-order mark (EF BB BF), which some editors write.
std::string_view without_bom(std::string_view text);

}  // namespace skinlab
