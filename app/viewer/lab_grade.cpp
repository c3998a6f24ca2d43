#include "app/viewer/lab_grade.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <exception>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/viewer/json_value.hpp"
#include "core/error.hpp"

extern char** environ;

namespace skinlab::viewer {

std::string program_beside_self(const char* name, const char* env) {
  if (const char* v = std::getenv(env); v && *v) return v;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::string beside = (self.parent_path() / name).string();
    if (access(beside.c_str(), X_OK) == 0) return beside;
  }
  return name;
}

int spawn_unblocked(pid_t& pid, char* const argv[], const posix_spawn_file_actions_t& actions) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  const int err = posix_spawnp(&pid, argv[0], &actions, &attr, argv, environ);
  posix_spawnattr_destroy(&attr);
  return err;
}

LabGrade::LabGrade(std::string dir) : dir_(std::move(dir)), thread_([this] { run(); }) {}

LabGrade::~LabGrade() {
  // A viewer closing while it grades does not wait for the grade: the grader goes,
  // its question's child with it (its pipe to the grader closes).
  if (const pid_t pid = child_.load(); pid > 0 && !finished_) kill(pid, SIGKILL);
  thread_.join();
}

namespace {

// Runs `args`, its standard output and standard error read to their ends; its exit status.
int run_capturing(const std::vector<std::string>& args, std::string& out, std::string& err, std::atomic<pid_t>& child) {
  int o[2], e[2];
  if (pipe2(o, O_CLOEXEC) != 0) throw Error(std::string("cannot start the grader: ") + std::strerror(errno));
  if (pipe2(e, O_CLOEXEC) != 0) {
    close(o[0]);
    close(o[1]);
    throw Error(std::string("cannot start the grader: ") + std::strerror(errno));
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, o[1], 1);
  posix_spawn_file_actions_adddup2(&actions, e[1], 2);
  pid_t pid = -1;
  const int spawn_error = spawn_unblocked(pid, argv.data(), actions);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error == 0) child = pid;
  close(o[1]);
  close(e[1]);
  if (spawn_error != 0) {
    close(o[0]);
    close(e[0]);
    throw Error("cannot start " + args[0] + ": " + std::strerror(spawn_error));
  }
  pollfd fds[2] = {{o[0], POLLIN, 0}, {e[0], POLLIN, 0}};
  std::string* into[2] = {&out, &err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char chunk[8192];
      const ssize_t n = read(fds[i].fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      } else {
        into[i]->append(chunk, static_cast<std::size_t>(n));
      }
    }
  }
  for (const pollfd& p : fds)
    if (p.fd >= 0) close(p.fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  child = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

void LabGrade::run() {
  try {
    std::string out, err;
    const int status = run_capturing(
        {program_beside_self("skinlab-cli", "SKINLAB_CLI"), "grade", "--lab", dir_, "--json"}, out, err, child_);
    if (status == 0 || status == 1) {
      report_ = parse_grade_report(out);
    } else {
      // A build error or a usage error: the grader's first line of stderr.
      const std::string first = err.substr(0, err.find('\n'));
      error_ = first.empty() ? "skinlab-cli grade exited with status " + std::to_string(status) : first;
    }
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  finished_ = true;
}

LabGradeReport parse_grade_report(const std::string& json) {
  const JsonValue doc = parse_json(json);
  LabGradeReport r;
  r.passed = static_cast<int>(doc["passed"].number);
  r.total = static_cast<int>(doc["total"].number);
  for (const JsonValue& q : doc["questions"].items) {
    GradedQuestion g;
    g.id = q["id"].text();
    g.status = q["status"].text();
    g.mistake = q["mistake"].text();
    g.hint = q["hint"].text();
    const JsonValue& c = q["case"];
    g.case_name = c["name"].text();
    g.input = c["input"].text();
    g.at = c["at"].text();
    g.expected = q["expected"].text();
    g.got = q["got"].text();
    r.questions.push_back(std::move(g));
  }
  if (doc["questions"].kind != JsonValue::Kind::array)
    throw Error("skinlab-cli grade --json: no questions in its report");
  return r;
}

}  // namespace skinlab::viewer
