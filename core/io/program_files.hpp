#pragma once
// Where Skinlab's programs find their own files: relative to the running program,
// the same way in the build tree and in an installed prefix. The program is in
// ROOT/bin (ROOT is build/, or the PREFIX of `make install`), and the rest is
//   ROOT/libexec/skinlab/skinlab-import   the isolated importer's helper
//   ROOT/share/skinlab/assets/cat         the project's own cat (a link to the
//                                         source's assets/ in the build tree)
//   ROOT/share/skinlab/lab                the lab's project (lab.hpp, library/) and
//                                         its stubs (student/), for skinlab-cli grade
//                                         (a link to the source's lab/ in the build tree)
//   ROOT/share/man/man1/*.1               the manual pages (written at build time)
// (CMakeLists.txt's SKINLAB_HELPER_DIR and SKINLAB_DATA_DIR, which the build tree
// mirrors). No path of the source or build tree is compiled into the programs, so
// an installed one reads nothing from them, and a prefix can be moved whole.
#include <string>
#include <string_view>

namespace skinlab {

// ROOT/`relative`, ROOT being the running program's directory's parent; `relative`
// alone when /proc/self/exe cannot be read.
std::string program_file(std::string_view relative);

// Where a program builds things for its user (the lab's libraries, below `relative`):
// ROOT/`relative` in the build tree (ROOT holds CMakeCache.txt: build/lab), else in
// the user's cache, $XDG_CACHE_HOME/skinlab/`relative` or ~/.cache/skinlab/`relative`
// (an installed prefix is the system's, /usr/local, and may not be writable).
std::string program_cache_file(std::string_view relative);

// "libexec/skinlab", "share/skinlab": the layout's folders under ROOT.
const char* helper_directory();
const char* data_directory();

}  // namespace skinlab
