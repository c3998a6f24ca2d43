// skinlab-import FILE: the isolated importer's helper (core/io/importer_process.hpp),
// started by import_with_assimp with its reply pipe as stdout; not a command for users.
#include <cstdio>

#include <fcntl.h>
#include <unistd.h>

#include "core/io/importer_process.hpp"

// Under AddressSanitizer (make asan), a malloc past the address-space limit returns
// null as it does in a plain build, so the limit gives its one line there too (ASan
// otherwise aborts with its own report). Its throwing operator new still aborts.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's test; gcc defines __SANITIZE_ADDRESS__
#define SKINLAB_IMPORTER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(SKINLAB_IMPORTER_ASAN)
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
#endif

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: skinlab-import FILE (started by Skinlab, its reply on stdout)\n");
    return 2;
  }
  // The pipe moves off stdout, which becomes /dev/null: nothing printed reaches the reply.
  const int reply_fd = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int null_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (reply_fd < 0 || null_fd < 0 || dup2(null_fd, STDOUT_FILENO) < 0) return skinlab::kImportExitOther;
  close(null_fd);
  // _exit: no atexit handler (a leak check, say) turns an answer given into a failure.
  _exit(skinlab::run_importer(argv[1], reply_fd));
}
