#pragma once
// The isolated importer's process (assimp_import.hpp's import_with_assimp): the
// helper program skinlab-import (app/importer), started as a fresh process image,
// reads one file with assimp and answers on a pipe. Both ends in one place:
//   - the parent starts it with posix_spawn (no fork of a process whose other
//     threads may hold locks): stdin /dev/null, stdout the pipe, stderr its own,
//     no other descriptor, every signal at its default and unblocked;
//   - the helper moves the pipe off stdout (stdout is then /dev/null, so nothing
//     assimp prints can reach the reply), sets its own limits and answers:
//     progress frames 'P' + a byte (a percentage), then 'M' + serialize_model
//     (model_wire.hpp) or 'E' + an Error's message, and exits 0; kImportExitMemory
//     past its address-space limit, kImportExitOther for anything else that stopped it.
#include <string>

#include <sys/types.h>

namespace skinlab {

constexpr int kImportExitMemory = 3;
constexpr int kImportExitOther = 4;

// The limits (for tests, SKINLAB_IMPORT_MEMORY_MB and SKINLAB_IMPORT_CPU_SECONDS
// override them): address space beyond what the helper maps at its start, CPU time.
inline constexpr long kImportMemoryLimitMb = 2048, kImportCpuLimitS = 30;  // without them
long import_memory_limit_mb();
long import_cpu_limit_s();

// The helper: $SKINLAB_IMPORTER, else libexec/skinlab/skinlab-import in this
// program's layout (program_files.hpp).
std::string importer_program();

// Starts the helper on `path`; its pid, and in `read_fd` the pipe's end to read
// (close-on-exec). Throws Error "PATH: cannot start the importer: WHY".
pid_t start_importer(const std::string& path, int& read_fd);

// The helper's side: signals to their defaults, the limits, assimp on a thread with
// a 512 MB stack, the frames and the reply on `reply_fd`. Returns the exit status.
int run_importer(const std::string& path, int reply_fd);

}  // namespace skinlab
