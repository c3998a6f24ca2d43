#pragma once
// Writing an output file whole or not at all. The bytes go to a temporary made with
// mkstemp beside the target (same directory, so the rename cannot cross file
// systems), every write and the close are checked, the data is synced, and only then
// is it renamed over the target. It never removes or replaces what it did not make:
//   - a target that is a directory is an error, and is left alone;
//   - a target that exists but is not a regular file (/dev/null, a FIFO, a
//     terminal) is written in place, never replaced by a regular file;
//   - a regular target that this user may not write is an error, and is left alone;
//   - on any failure the temporary is removed and an existing target is untouched.
// Errors carry the system's reason (strerror).
#include <string>
#include <string_view>

namespace skinlab {

// Throws Error "PATH: REASON" when the file cannot be written.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace skinlab
