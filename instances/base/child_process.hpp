// Child processes that send one message back to their parent: a hard time limit for library calls
// that check theirs too rarely, and the processes of a study's parallel runs.
//
// CBC and Ipopt check their time limits only between phases. CBC's set-up before the search
// (LP, matrix copies for its cut generators) and Ipopt's initialization (a first sparse
// factorization) run for seconds on a large model, ten times longer on a loaded machine, and
// neither can be stopped from another thread: the C interfaces have no asynchronous stop, and
// CBC and Clp take over SIGINT while they run. A child process can be stopped. The parent waits
// for the child's result or for the deadline (or the interrupt flag), whichever comes first,
// and kills the child (SIGKILL) when the deadline passes: the caller gets control back within
// the limit plus `grace`, without the child's result, and reports what it knows instead of
// overrunning.
//
// The child runs `work` on a copy-on-write snapshot of the parent and sends what it returns
// through a pipe (a message of instances/base/byte_message.hpp, or any bytes); it ends with
// _exit, so the parent's atexit handlers, destructors and buffered output do not run twice
// (stdout and stderr are flushed before the fork; what the child prints itself is flushed before
// it exits). Only the calling thread exists in the child, so `work` must not wait for other
// threads of the parent, and the caller must be the process's only running thread: a lock
// another thread holds at the fork (the allocator's under AddressSanitizer, a stdio stream's)
// stays taken forever in the child. osvp never forks beside another thread: visibility and
// rendering join their threads before they return, and a study runs its parallel runs as
// processes (analysis/study/study_runner.hpp). The child dies with its parent
// (PR_SET_PDEATHSIG), so a killed parent leaves no solver running.
//
// Invariant of ChildProcess: while it owns a child (pid() > 0) the child has not been reaped;
// the destructor kills and reaps a child still owned, so an exception in the parent leaves no
// child running and no zombie.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "instances/base/deadline.hpp"

namespace osvp {

// The exit codes of a child that sent no message (0: it sent all of it).
inline constexpr int kChildCouldNotSend = 2;
inline constexpr int kChildThrew = 3;          // `work` threw an exception other than Interrupted
inline constexpr int kChildInterrupted = 130;  // `work` threw Interrupted

class ChildProcess {
 public:
  // kOwn: the child leads a process group of its own, so that kill() also stops the processes
  // it starts itself (a study run's CBC or Ipopt child).
  enum class Group { kParents, kOwn };

  // Forks a child that runs `work`, writes what it returns to the pipe and exits. Throws
  // std::runtime_error when the pipe or the fork cannot be made.
  ChildProcess(const std::function<std::string()>& work, Group group);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

  // Reads what the child has written (one read; call when poll says the pipe is readable).
  // False once the pipe is at its end: the child has exited or died.
  bool read_some();
  // After read_some returned false: closes the pipe and reaps the child; its waitpid status.
  int wait();
  // SIGKILL to the child (and its group, when it has its own); closes the pipe, reaps it.
  void kill();

 private:
  void release();

  pid_t pid_ = -1;
  int fd_ = -1;
  Group group_ = Group::kParents;
  std::string bytes_;
};

// Waits up to `milliseconds` until at least one of `children` has something to read (or is at
// the end of its pipe). ready[k] says whether children[k] is; all false after the timeout or a
// signal (EINTR: the caller looks at its interrupt flag and calls again).
std::vector<bool> wait_readable(const std::vector<const ChildProcess*>& children, int milliseconds);

// Why a child sent no message, from its waitpid status: "<who> was killed by signal 9",
// "<who> failed with an exception", "<who> exited with code 1", ...
std::string describe_child_exit(int status, const std::string& who);

// Writes all of `bytes` to a file descriptor (retrying short writes and EINTR); false on error.
bool write_all(int fd, const std::string& bytes);

struct ChildOutcome {
  enum class Kind {
    kFinished,     // the child returned; `bytes` holds its result
    kTimedOut,     // killed at the deadline
    kInterrupted,  // killed because the interrupt flag was set
    kFailed,       // fork or pipe failed, or the child died (crash, signal); see `message`
  };
  Kind kind = Kind::kFailed;
  std::string bytes;
  std::string message;
  double seconds = 0;  // wall time in the parent, fork to result (or kill)
};

// Runs `work` in a child process; waits until it returns or until `deadline` is `grace`
// seconds past its limit (or interrupted), then kills it. `who` names the child in `message`
// ("the solver process").
ChildOutcome run_in_child(const std::function<std::string()>& work, const Deadline& deadline,
                          double grace_seconds, const std::string& who = "the child process");

// The hard deadline of a child: the limit plus 5 % plus 30 ms, inside the promised limit plus
// 10 % plus 50 ms, leaving the rest for the kill, the pipe and the caller's own reporting.
double child_grace_seconds(const Deadline& deadline);

}  // namespace osvp
