#include "solvers/child_process.hpp"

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
#include <stdexcept>

namespace osvp {
namespace {

// Longest wait between two looks at the interrupt flag.
constexpr int kPollMilliseconds = 5;

[[noreturn]] void run_child(int fd, const std::function<std::string()>& work) {
  int code = 0;
  try {
    if (!write_all(fd, work())) code = 2;
  } catch (...) {
    code = 3;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::_exit(code);
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status))
    return "the solver process was killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
    return "the solver process failed with an exception";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2)
    return "the solver process could not send its result";
  return "the solver process exited with code " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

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

void ByteReader::fail() {
  throw std::runtime_error("malformed result from the solver process");
}

ChildOutcome run_in_child(const std::function<std::string()>& work, const Deadline& deadline,
                          double grace_seconds) {
  const Deadline clock;
  ChildOutcome out;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    out.message = std::string("cannot create a pipe: ") + std::strerror(errno);
    return out;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    out.message = std::string("cannot start the solver process: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return out;
  }
  if (pid == 0) {
    ::close(fds[0]);
    // Dies with the parent: a killed osvp (or study run process) leaves no solver behind.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    run_child(fds[1], work);
  }
  ::close(fds[1]);
  bool eof = false;
  char buffer[1 << 16];
  while (!eof) {
    const double left = deadline.remaining() + grace_seconds;
    if (deadline.interrupted() || !(left > 0)) {
      ::kill(pid, SIGKILL);
      ::close(fds[0]);
      wait_for(pid);
      out.kind =
          deadline.interrupted() ? ChildOutcome::Kind::kInterrupted : ChildOutcome::Kind::kTimedOut;
      out.seconds = clock.elapsed();
      return out;
    }
    const int ms =
        static_cast<int>(std::clamp(std::ceil(left * 1000), 1.0, double{kPollMilliseconds}));
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, ms);
    if (ready <= 0) continue;  // timeout, or EINTR (Ctrl-C): look at the clock and the flag
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      out.bytes.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      eof = true;
    }
  }
  ::close(fds[0]);
  const int status = wait_for(pid);
  out.seconds = clock.elapsed();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    out.kind = ChildOutcome::Kind::kFinished;
  } else {
    out.kind = ChildOutcome::Kind::kFailed;
    out.message = describe_exit(status);
    out.bytes.clear();
  }
  return out;
}

double child_grace_seconds(const Deadline& deadline) {
  const double limit = std::isfinite(deadline.limit()) ? std::max(0.0, deadline.limit()) : 0.0;
  return 0.05 * limit + 0.03;
}

std::string encode_solution(const Solution& s) {
  ByteWriter w;
  std::vector<std::int32_t> columns;
  for (ColumnIndex j : s.columns) columns.push_back(j.value());
  w.put_vector(columns);
  w.put(s.objective);
  w.put(static_cast<std::int32_t>(s.status));
  w.put(s.lower_bound);
  w.put_string(s.backend);
  w.put(s.seconds);
  w.put(s.seed);
  w.put_string(s.message);
  w.put<std::uint64_t>(s.options.size());
  for (const auto& [k, v] : s.options) {
    w.put_string(k);
    w.put_string(v);
  }
  w.put<std::uint64_t>(s.statistics.size());
  for (const auto& [k, v] : s.statistics) {
    w.put_string(k);
    w.put(v);
  }
  return w.take();
}

Solution decode_solution(const std::string& bytes) {
  ByteReader r(bytes);
  Solution s;
  for (std::int32_t j : r.get_vector<std::int32_t>()) s.columns.emplace_back(j);
  s.objective = r.get<double>();
  const auto status = r.get<std::int32_t>();
  if (status < 0 || status > static_cast<std::int32_t>(SolveStatus::kUnknown))
    throw std::runtime_error("malformed result from the solver process");
  s.status = static_cast<SolveStatus>(status);
  s.lower_bound = r.get<double>();
  s.backend = r.get_string();
  s.seconds = r.get<double>();
  s.seed = r.get<std::uint64_t>();
  s.message = r.get_string();
  const auto n_options = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_options; ++k) {
    std::string key = r.get_string();
    s.options.emplace_back(std::move(key), r.get_string());
  }
  const auto n_statistics = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_statistics; ++k) {
    std::string key = r.get_string();
    s.statistics.emplace_back(std::move(key), r.get<double>());
  }
  return s;
}

Solution solve_in_child(const std::function<Solution()>& solve, const Deadline& deadline,
                        const std::string& what) {
  const ChildOutcome out = run_in_child([&] { return encode_solution(solve()); }, deadline,
                                        child_grace_seconds(deadline));
  if (out.kind == ChildOutcome::Kind::kFinished) return decode_solution(out.bytes);
  Solution s;
  s.status = SolveStatus::kUnknown;
  s.lower_bound = 0;
  switch (out.kind) {
    case ChildOutcome::Kind::kTimedOut:
      s.message = "time limit: " + what + " did not stop in time and was stopped";
      break;
    case ChildOutcome::Kind::kInterrupted:
      s.message = "interrupted";
      break;
    default:
      s.message = what + " failed: " + out.message;
  }
  s.seconds = out.seconds;
  return s;
}

}  // namespace osvp
