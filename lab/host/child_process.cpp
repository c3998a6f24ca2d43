#include "lab/host/child_process.hpp"

#include <cerrno>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cxxabi.h>
#include <exception>
#include <memory>
#include <typeinfo>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.hpp"
#include "lab/host/lab_worker_protocol.hpp"
#include "lab/lab.hpp"

namespace skinlab::lab_host {

namespace {

// Frame tags, child to parent.
constexpr char kEntering = 'F', kLeft = 'f', kStep = 'S', kReply = 'R', kNotStarted = 'N', kException = 'X';

std::string demangled(const char* name) {
  int status = 0;
  std::unique_ptr<char, decltype(&std::free)> d(abi::__cxa_demangle(name, nullptr, nullptr, &status), &std::free);
  return status == 0 && d ? std::string(d.get()) : std::string(name);
}

}  // namespace

std::string describe_current_exception() {
  try {
    throw;
  } catch (const std::exception& e) {
    return demangled(typeid(e).name()) + " (" + e.what() + ")";
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    return t ? demangled(t->name()) : std::string("an exception of unknown type");
  }
}

// The child, after fork: its stdio, signals and limits, then the body; the
// frame that says how the body ended.
class ChildRunner {
 public:
  [[noreturn]] static void run(const std::function<void(ChildChannel&)>& body, const ChildLimits& limits, int fd) {
    if (const int null = open("/dev/null", O_RDONLY); null >= 0) {
      dup2(null, 0);
      close(null);
    }
    dup2(2, 1);
    for (const int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGXCPU, SIGPIPE, SIGTERM, SIGINT})
      std::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    const auto cpu = static_cast<rlim_t>(std::ceil(limits.cpu_seconds));
    const rlimit cpu_limit{cpu, cpu + 1};  // SIGXCPU at the first, SIGKILL at the second
    setrlimit(RLIMIT_CPU, &cpu_limit);

    ChildChannel channel(fd);
    try {
      body(channel);
    } catch (const ::lab::not_started& e) {
      channel.send(kNotStarted, e.what());
    } catch (...) {
      channel.send(kException, describe_current_exception());
    }
    std::fflush(stdout);
    std::_Exit(0);  // no atexit handlers, no leak report: the parent's process is not this one's
  }
};

void ChildChannel::send(char tag, std::string_view bytes) {
  const auto n = static_cast<std::uint32_t>(bytes.size());
  std::string frame(1, tag);
  frame.append(reinterpret_cast<const char*>(&n), sizeof n);
  frame.append(bytes);
  if (!write_all(fd_, frame)) std::_Exit(111);  // the parent is gone
}

void ChildChannel::entering(std::string_view function) { send(kEntering, function); }
void ChildChannel::left() { send(kLeft, {}); }
void ChildChannel::step(std::string_view name) { send(kStep, name); }
void ChildChannel::reply(std::string_view payload) { send(kReply, payload); }

}  // namespace skinlab::lab_host

namespace skinlab::lab_host {

namespace {

// What the parent has read so far: the frames' effect on the outcome.
struct FrameReader {
  std::string buffer;
  ChildOutcome outcome;
  bool replied = false, ended = false;  // a reply, or a not_started / exception frame

  void take(const char* data, std::size_t n) {
    buffer.append(data, n);
    constexpr std::size_t header = 1 + sizeof(std::uint32_t);
    while (buffer.size() >= header) {
      std::uint32_t length = 0;
      std::memcpy(&length, buffer.data() + 1, sizeof length);
      if (buffer.size() < header + length) return;
      const char tag = buffer[0];
      std::string text = buffer.substr(header, length);
      buffer.erase(0, header + length);
      switch (tag) {
        case kEntering: outcome.function = std::move(text); break;
        case kLeft: outcome.function.clear(); break;
        case kStep: outcome.step = std::move(text); break;
        case kReply:
          outcome.payload = std::move(text);
          replied = true;
          break;
        case kNotStarted:
          outcome.end = ChildEnd::not_started;
          outcome.message = std::move(text);
          ended = true;
          break;
        case kException:
          outcome.end = ChildEnd::exception;
          outcome.message = std::move(text);
          ended = true;
          break;
        default: break;
      }
    }
  }
};

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

std::string ChildOutcome::describe() const {
  const std::string where = function.empty() ? std::string() : " in " + function;
  switch (end) {
    case ChildEnd::replied: return "answered";
    case ChildEnd::not_started: return "not started" + (function.empty() ? std::string() : " (" + function + ")");
    case ChildEnd::exception: return "threw " + message + where;
    case ChildEnd::crashed: return "crashed (" + message + ")" + where;
    case ChildEnd::timed_out:
      return "timed out after " + seconds_text(limit_seconds) + " s" + (wall_clock ? " (waiting)" : "") + where;
  }
  return "ended";
}

ChildOutcome run_in_child(const std::function<void(ChildChannel&)>& body, const ChildLimits& limits) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("cannot start a child process: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered before the fork is written twice
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    close(fds[0]);
    close(fds[1]);
    throw Error(std::string("cannot start a child process: ") + std::strerror(err));
  }
  if (pid == 0) {
    close(fds[0]);
    ChildRunner::run(body, limits, fds[1]);
  }
  close(fds[1]);

  FrameReader reader;
  bool killed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.wall_seconds);
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;  // the deadline, checked above
    char chunk[4096];
    const ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child is gone
    reader.take(chunk, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  ChildOutcome out = std::move(reader.outcome);
  if (killed || (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL))) {
    out.end = ChildEnd::timed_out;
    out.wall_clock = killed;
    out.limit_seconds = killed ? limits.wall_seconds : std::ceil(limits.cpu_seconds);
  } else if (WIFSIGNALED(status)) {
    out.end = ChildEnd::crashed;
    out.signal = WTERMSIG(status);
    out.message = "signal " + std::to_string(out.signal);
  } else if (reader.ended) {
    // not_started or exception, as the frame said
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && reader.replied) {
    out.end = ChildEnd::replied;
    out.function.clear();
  } else {
    out.end = ChildEnd::crashed;
    out.message = WIFEXITED(status) && WEXITSTATUS(status) != 0 ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                                : std::string("exited before answering");
  }
  return out;
}

ChildLimits lab_child_limits() {
  ChildLimits limits;
  if (const char* v = std::getenv("SKINLAB_LAB_CPU_SECONDS"); v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (*end == '\0' && s > 0.0 && s <= 3600.0) limits.cpu_seconds = s;
  }
  limits.wall_seconds = std::max(60.0, 6.0 * limits.cpu_seconds);
  return limits;
}

}  // namespace skinlab::lab_host
