// The helper's side of the isolated import (importer_process.hpp): the only part
// of the importer that calls assimp, in a file of its own so that a program that
// only starts the helper (the viewer, skinlab-cli) links no assimp code.
#include "core/io/importer_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/io/assimp_import.hpp"
#include "core/io/model_wire.hpp"

namespace skinlab {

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
