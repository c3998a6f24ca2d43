#include "core/io/importer_process.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/io/program_files.hpp"

namespace skinlab {

namespace {

// Environment overrides are for the tests.
long limit_from_env(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return *end == '\0' && n > 0 ? n : fallback;
}

// A descriptor of the pipe moved to 3 or above (close-on-exec kept), so that the
// spawn's dup2 onto stdout never meets itself (a parent started with stdout closed).
int above_stdio(int fd) {
  if (fd > 2) return fd;
  const int moved = fcntl(fd, F_DUPFD_CLOEXEC, 3);
  close(fd);
  return moved;
}

// The child's stdio and nothing else: stdin /dev/null, stdout the pipe, stderr kept.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  explicit SpawnSetup(int reply_fd) {
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, reply_fd, 1);
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);  // whatever the caller left without O_CLOEXEC
    posix_spawnattr_init(&attr);
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &all);  // an ignored SIGPIPE, say, is not the helper's
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

long import_memory_limit_mb() { return limit_from_env("SKINLAB_IMPORT_MEMORY_MB", kImportMemoryLimitMb); }
long import_cpu_limit_s() { return limit_from_env("SKINLAB_IMPORT_CPU_SECONDS", kImportCpuLimitS); }

std::string importer_program() {
  if (const char* env = std::getenv("SKINLAB_IMPORTER"); env && *env) return env;
  return program_file(std::string(helper_directory()) + "/skinlab-import");
}

pid_t start_importer(const std::string& path, int& read_fd) {
  const std::string program = importer_program();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error(path + ": cannot start the importer: " + std::strerror(errno));
  fds[0] = above_stdio(fds[0]);
  fds[1] = above_stdio(fds[1]);
  if (fds[0] < 0 || fds[1] < 0) {
    const int err = errno;
    for (const int fd : fds)
      if (fd >= 0) close(fd);
    throw Error(path + ": cannot start the importer: " + std::strerror(err));
  }
  pid_t pid = -1;
  int err = 0;
  {
    SpawnSetup setup(fds[1]);
    std::vector<char*> argv{const_cast<char*>(program.c_str()), const_cast<char*>(path.c_str()), nullptr};
    err = posix_spawn(&pid, program.c_str(), &setup.actions, &setup.attr, argv.data(), environ);
  }
  close(fds[1]);  // the child's end: EOF once it exits or dies
  if (err != 0) {
    close(fds[0]);
    throw Error(path + ": cannot start the importer: " + program + ": " + std::strerror(err));
  }
  read_fd = fds[0];
  return pid;
}

}  // namespace skinlab
