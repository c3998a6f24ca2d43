#pragma once
// Running code that may crash or never return (a student's lab functions) in a
// child process with a time limit, and saying how it ended and in which lab
// function: "crashed (signal 11) in apply_skinning", "timed out after 10 s in
// inversed", "threw std::out_of_range (vector::_M_range_check) in multiply".
//
// The child is a fork() of the caller: call it from a process with one thread
// (the grader, a helper program). A threaded program (the viewer) runs it in a
// helper process of its own, since the fork of a threaded process may find a
// lock held by a thread that is not there.
#include <functional>
#include <string>
#include <string_view>

namespace skinlab::lab_host {

// The child's side: what it tells the parent as it goes, in frames on a pipe.
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  // The lab function about to run, named if the child dies in it; left() once it returned.
  void entering(std::string_view function);
  void left();
  // What the child is doing now (a grader's case), named if it dies there.
  void step(std::string_view name);
  // The answer; the last one sent counts.
  void reply(std::string_view payload);

 private:
  friend class ChildRunner;  // child_process.cpp: the frames that end a child
  void send(char tag, std::string_view bytes);
  int fd_;
};

struct ChildLimits {
  // CPU seconds (RLIMIT_CPU): an endless loop, measured fairly on a loaded machine.
  double cpu_seconds = 10.0;
  // Wall-clock seconds: a child that waits (sleeps, blocks) without computing.
  double wall_seconds = 60.0;
};

enum class ChildEnd {
  replied,      // the body returned; payload is its last reply
  not_started,  // the body threw lab::not_started (a stub)
  exception,    // the body threw something else
  crashed,      // a signal, or an exit before answering
  timed_out,    // past a limit, then killed
};

struct ChildOutcome {
  ChildEnd end = ChildEnd::crashed;
  std::string payload;         // replied: the last reply
  std::string function;        // the lab function running when it ended, "" when none
  std::string step;            // the last step announced, "" when none
  std::string message;         // exception: "TYPE (what())"; not_started: what(); crashed: "signal 11", "exit status 3"
  int signal = 0;              // crashed by a signal
  double limit_seconds = 0.0;  // timed_out: the limit passed
  bool wall_clock = false;     // timed_out: the wall-clock limit (else CPU time)

  // One line: "crashed (signal 11) in apply_skinning", "timed out after 10 s in
  // inversed", "threw std::out_of_range (…) in multiply", "not started (slerp)".
  std::string describe() const;
};

// Runs body(channel) in a child process under `limits`: stdin /dev/null, its
// standard output sent to standard error (a student's prints never reach the
// caller's output), crash signals at their defaults (a sanitizer's handlers too),
// no core file. Returns once the child is gone.
ChildOutcome run_in_child(const std::function<void(ChildChannel&)>& body, const ChildLimits& limits);

// The exception being handled (call it in a catch block) as the child reports
// one: "TYPE (what())", the type demangled.
std::string describe_current_exception();

// The limits for a lab function: 10 s of CPU time unless SKINLAB_LAB_CPU_SECONDS
// says otherwise (tests), and six times that, at least 60 s, of wall-clock time.
ChildLimits lab_child_limits();

}  // namespace skinlab::lab_host
