#include "instances/base/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <utility>

#include "instances/base/byte_message.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

// Longest wait between two looks at the interrupt flag.
constexpr int kPollMilliseconds = 5;

[[noreturn]] void run_child(int fd, const std::function<std::string()>& work) {
  int code = 0;
  try {
    if (!write_all(fd, work())) code = kChildCouldNotSend;
  } catch (const Interrupted&) {
    code = kChildInterrupted;
  } catch (...) {
    code = kChildThrew;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::_exit(code);
}

int reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

void ByteReader::fail() {
  throw std::runtime_error("malformed message from a child process");
}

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

ChildProcess::ChildProcess(const std::function<std::string()>& work, Group group) : group_(group) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot start a child process: ") + std::strerror(error));
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (group == Group::kOwn) ::setpgid(0, 0);
    // Dies with the parent: a killed osvp (or study run process) leaves no solver behind.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    run_child(fds[1], work);
  }
  if (group == Group::kOwn) ::setpgid(pid, pid);  // also here: the group exists before any kill
  ::close(fds[1]);
  pid_ = pid;
  fd_ = fds[0];
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) kill();
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), fd_(other.fd_), group_(other.group_), bytes_(std::move(other.bytes_)) {
  other.pid_ = -1;
  other.fd_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0) kill();
    pid_ = std::exchange(other.pid_, -1);
    fd_ = std::exchange(other.fd_, -1);
    group_ = other.group_;
    bytes_ = std::move(other.bytes_);
  }
  return *this;
}

bool ChildProcess::read_some() {
  char buffer[1 << 16];
  const ssize_t n = ::read(fd_, buffer, sizeof buffer);
  if (n > 0) bytes_.append(buffer, static_cast<std::size_t>(n));
  return n > 0 || (n < 0 && errno == EINTR);
}

int ChildProcess::wait() {
  ::close(fd_);
  const int status = reap(pid_);
  release();
  return status;
}

void ChildProcess::kill() {
  if (group_ == Group::kOwn) ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  ::close(fd_);
  reap(pid_);
  release();
}

void ChildProcess::release() {
  pid_ = -1;
  fd_ = -1;
}

std::vector<bool> wait_readable(const std::vector<const ChildProcess*>& children,
                                int milliseconds) {
  std::vector<pollfd> polls;
  polls.reserve(children.size());
  for (const ChildProcess* c : children) polls.push_back(pollfd{c->fd(), POLLIN, 0});
  std::vector<bool> ready(children.size(), false);
  if (::poll(polls.data(), polls.size(), milliseconds) <= 0) return ready;  // or EINTR
  for (std::size_t k = 0; k < polls.size(); ++k) ready[k] = polls[k].revents != 0;
  return ready;
}

std::string describe_child_exit(int status, const std::string& who) {
  if (WIFSIGNALED(status)) return who + " was killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildThrew)
    return who + " failed with an exception";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildCouldNotSend)
    return who + " could not send its result";
  return who + " exited with code " + std::to_string(WEXITSTATUS(status));
}

ChildOutcome run_in_child(const std::function<std::string()>& work, const Deadline& deadline,
                          double grace_seconds, const std::string& who) {
  const Deadline clock;
  ChildOutcome out;
  std::optional<ChildProcess> child;
  try {
    child.emplace(work, ChildProcess::Group::kParents);
  } catch (const std::runtime_error& e) {
    out.message = e.what();
    return out;
  }
  while (true) {
    const double left = deadline.remaining() + grace_seconds;
    if (deadline.interrupted() || !(left > 0)) {
      child->kill();
      out.kind =
          deadline.interrupted() ? ChildOutcome::Kind::kInterrupted : ChildOutcome::Kind::kTimedOut;
      out.seconds = clock.elapsed();
      return out;
    }
    const int ms =
        static_cast<int>(std::clamp(std::ceil(left * 1000), 1.0, double{kPollMilliseconds}));
    // A timeout, or EINTR (Ctrl-C): look at the clock and the flag again.
    if (!wait_readable({&*child}, ms)[0]) continue;
    if (!child->read_some()) break;
  }
  out.bytes = child->bytes();
  const int status = child->wait();
  out.seconds = clock.elapsed();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    out.kind = ChildOutcome::Kind::kFinished;
  } else {
    out.kind = ChildOutcome::Kind::kFailed;
    out.message = describe_child_exit(status, who);
    out.bytes.clear();
  }
  return out;
}

double child_grace_seconds(const Deadline& deadline) {
  const double limit = std::isfinite(deadline.limit()) ? std::max(0.0, deadline.limit()) : 0.0;
  return 0.05 * limit + 0.03;
}

}  // namespace osvp
