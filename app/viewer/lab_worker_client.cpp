#include "app/viewer/lab_worker_client.hpp"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/viewer/lab_grade.hpp"
#include "core/error.hpp"

namespace skinlab::viewer {

std::string lab_worker_program() { return program_beside_self("skinlab-lab-worker", "SKINLAB_LAB_WORKER"); }

LabWorkerClient::LabWorkerClient(const lab_host::BuiltLab& built) {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw Error(std::string("cannot start the lab worker: ") + std::strerror(errno));
  const std::string program = lab_worker_program();
  std::vector<std::string> args{program, built.build_dir, built.library};
  if (!built.shader.empty()) args.push_back(built.shader);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  const int err = spawn_unblocked(pid_, argv.data(), actions);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (err != 0) {
    close(fds[0]);
    throw Error("cannot start the lab worker " + program + ": " + std::strerror(err));
  }
  fd_ = fds[0];
}

LabWorkerClient::~LabWorkerClient() {
  if (fd_ >= 0) close(fd_);  // the worker reads the end of its input and exits
  if (!reaped_ && pid_ > 0) {
    kill(pid_, SIGKILL);  // without waiting for a request under way (its child dies with its socket)
    while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
  }
}

bool LabWorkerClient::send(std::string_view request) {
  if (ended_) return false;
  // The frame's length, then its bytes, from where they are (nothing copied: a
  // request a frame allocates nothing).
  const auto n = static_cast<std::uint32_t>(request.size());
  for (const std::string_view part : {std::string_view(reinterpret_cast<const char*>(&n), sizeof n), request}) {
    std::size_t sent = 0;
    while (sent < part.size()) {
      const ssize_t w = ::send(fd_, part.data() + sent, part.size() - sent, MSG_NOSIGNAL);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        ended_ = true;
        return false;
      }
      sent += static_cast<std::size_t>(w);
    }
  }
  return true;
}

bool LabWorkerClient::poll(std::string& answer) {
  if (frames_.next(answer)) return true;
  char chunk[65536];
  while (!ended_) {
    const ssize_t r = recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (r <= 0) {
      ended_ = true;
      break;
    }
    frames_.take(chunk, static_cast<std::size_t>(r));
  }
  return frames_.next(answer);
}

std::string LabWorkerClient::how_it_ended() {
  if (!reaped_ && pid_ > 0) {
    if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  }
  if (!reaped_) return "ended";
  if (WIFSIGNALED(status_)) return "crashed (signal " + std::to_string(WTERMSIG(status_)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status_));
}

}  // namespace skinlab::viewer
