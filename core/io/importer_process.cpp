#include "core/io/importer_process.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/io/assimp_import.hpp"
#include "core/io/model_wire.hpp"

#ifndef SKINLAB_IMPORTER_PATH
#define SKINLAB_IMPORTER_PATH "skinlab-import"
#endif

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

long import_memory_limit_mb() { return limit_from_env("SKINLAB_IMPORT_MEMORY_MB", 2048); }
long import_cpu_limit_s() { return limit_from_env("SKINLAB_IMPORT_CPU_SECONDS", 30); }

std::string importer_program() {
  if (const char* env = std::getenv("SKINLAB_IMPORTER"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::string beside = (self.parent_path() / "skinlab-import").string();
    if (access(beside.c_str(), X_OK) == 0) return beside;
  }
  return SKINLAB_IMPORTER_PATH;  // a program outside the build's bin directory (a test driver, say)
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

namespace {

constexpr std::size_t kChildStack = std::size_t{512} << 20;  // assimp recurses once per node level

struct ChildJob {
  std::string path;
  int fd = -1;
  int status = kImportExitOther;
};

bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// A reply: its tag, then its bytes. (Not "M" + bytes, which gcc 12 inlines into a
// false -Wrestrict warning.)
std::string tagged(char tag, std::string_view bytes) {
  std::string reply(1, tag);
  reply.append(bytes);
  return reply;
}

void send_progress(int fd, int percent) {
  write_all(fd, std::string{'P', static_cast<char>(static_cast<unsigned char>(percent))});
}

// The helper's open descriptors, for the test that none of the parent's leaked in:
// "open files: 0 /dev/null, 1 /dev/null, 2, 3 pipe" (stderr's target is the parent's).
std::string open_files() {
  std::string list;
  for (int fd = 0; fd < 4096; ++fd) {
    if (fcntl(fd, F_GETFD) < 0) continue;
    std::string entry = std::to_string(fd);
    char target[256] = {};
    const std::string link = "/proc/self/fd/" + std::to_string(fd);
    if (fd != 2 && readlink(link.c_str(), target, sizeof target - 1) > 0)
      entry += std::string(" ") + (std::strncmp(target, "pipe:", 5) == 0 ? "pipe" : target);
    list += (list.empty() ? "" : ", ") + entry;
  }
  return "open files: " + list;
}

// Test only: SKINLAB_TEST_IMPORTER makes the helper fail on purpose, to exercise the
// parent's handling of each way a child can end (never set it otherwise).
void test_misbehaviour() {
  const char* mode = std::getenv("SKINLAB_TEST_IMPORTER");
  if (!mode) return;
  const std::string m = mode;
  if (m == "segv") {
    std::raise(SIGSEGV);
  } else if (m == "abort") {
    std::abort();
  } else if (m == "allocate") {
    static std::vector<void*> hoard;
    for (;;) {
      void* p = std::malloc(std::size_t{64} << 20);
      if (!p) throw std::bad_alloc();
      hoard.push_back(p);
    }
  } else if (m == "spin") {
    volatile unsigned long spins = 0;
    for (;;) spins = spins + 1u;
  } else if (m == "sleep") {  // blocked without CPU: only the parent's wall-clock deadline ends it
    for (;;) pause();
  } else if (m == "garbage") {
    throw std::string("SKLW garbage");
  } else if (m == "fds") {
    throw Error(open_files());
  }
}

// Reads /proc/self/statm's first field: the address space already mapped, in bytes.
std::size_t mapped_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  if (f) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

void set_limits() {
  // Counted from what the helper maps now (its libraries, this thread's stack).
  const rlim_t as = static_cast<rlim_t>(mapped_bytes()) + (static_cast<rlim_t>(import_memory_limit_mb()) << 20);
  const rlimit mem{as, as};
  const rlimit cpu{static_cast<rlim_t>(import_cpu_limit_s()), static_cast<rlim_t>(import_cpu_limit_s()) + 5};
  const rlimit no_core{0, 0};  // a crash leaves no core file behind
  setrlimit(RLIMIT_AS, &mem);
  setrlimit(RLIMIT_CPU, &cpu);
  setrlimit(RLIMIT_CORE, &no_core);
}

void* child_thread(void* arg) {
  auto& job = *static_cast<ChildJob*>(arg);
  set_limits();
  try {
    std::string reply;
    try {
      test_misbehaviour();
      const int fd = job.fd;
      const Model model = import_with_assimp_in_process(job.path, [fd](int percent) { send_progress(fd, percent); });
      send_progress(job.fd, 100);  // mapped: the reply follows
      reply = tagged('M', serialize_model(model));
    } catch (const Error& e) {
      reply = tagged('E', e.what());
    } catch (const std::string& garbage) {
      reply = garbage;
    }
    job.status = write_all(job.fd, reply) ? 0 : kImportExitOther;
  } catch (const std::bad_alloc&) {
    job.status = kImportExitMemory;
  } catch (...) {
    job.status = kImportExitOther;
  }
  return nullptr;
}

}  // namespace

int run_importer(const std::string& path, int reply_fd) {
  // A crash is reported by the parent from the signal that ended the helper: no
  // handler of a runtime (a sanitizer's, say) turns it into an exit status.
  for (int sig = 1; sig < NSIG; ++sig)
    if (sig != SIGKILL && sig != SIGSTOP) std::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  pthread_sigmask(SIG_SETMASK, &none, nullptr);
  ChildJob job{path, reply_fd};
  pthread_attr_t attr;
  pthread_t thread;
  if (pthread_attr_init(&attr) != 0 || pthread_attr_setstacksize(&attr, kChildStack) != 0 ||
      pthread_create(&thread, &attr, child_thread, &job) != 0)
    return kImportExitOther;
  pthread_join(thread, nullptr);
  return job.status;
}

}  // namespace skinlab
