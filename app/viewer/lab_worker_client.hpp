#pragma once
// The viewer's end of its lab worker (lab/worker/main.cpp), the helper process
// that runs a student's lab functions: started on a built lab library, sent
// requests, read without blocking (the frame loop polls it once a frame), and
// stopped when the library changes or the viewer ends. One socket carries both
// directions, so a worker that died gives an end of input, never a SIGPIPE.
#include <string>
#include <string_view>

#include <sys/types.h>

#include "lab/host/lab_build.hpp"
#include "lab/host/lab_worker_protocol.hpp"

namespace skinlab::viewer {

class LabWorkerClient {
 public:
  // Starts the worker on `built` (skinlab-lab-worker beside this program, or
  // SKINLAB_LAB_WORKER); throws Error when it cannot start.
  explicit LabWorkerClient(const lab_host::BuiltLab& built);
  ~LabWorkerClient();  // the worker's input closes, it exits; killed if it lingers
  LabWorkerClient(const LabWorkerClient&) = delete;
  LabWorkerClient& operator=(const LabWorkerClient&) = delete;

  // A request (lab_worker_protocol.hpp); false when the worker is gone.
  bool send(std::string_view request);
  // The next whole answer arrived so far, without waiting; false when none.
  bool poll(std::string& answer);
  // Whether the worker ended (its output closed), and then how ("signal 11").
  bool ended() const { return ended_; }
  std::string how_it_ended();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  bool ended_ = false, reaped_ = false;
  int status_ = 0;
  lab_host::FrameAssembler frames_;
};

// The worker program: SKINLAB_LAB_WORKER, else skinlab-lab-worker beside this
// program, else that name on the PATH.
std::string lab_worker_program();

}  // namespace skinlab::viewer
