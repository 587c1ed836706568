// A hard time limit for library calls that check theirs too rarely: run them in a child process.
//
// CBC and Ipopt check their time limits only between phases. CBC's set-up before the search
// (LP, matrix copies for its cut generators) and Ipopt's initialization (a first sparse
// factorization) run for seconds on a large model, ten times longer on a loaded machine, and
// neither can be stopped from another thread: the C interfaces have no asynchronous stop, and
// CBC and Clp take over SIGINT while they run. A child process can be stopped. The parent waits
// for the child's result or for the deadline (or the interrupt flag), whichever comes first,
// and kills the child (SIGKILL) when the deadline passes: the caller gets control back within
// the limit plus `grace`, without the child's result, and reports what it knows (status unknown,
// bound 0) instead of overrunning.
//
// The child runs `work` on a copy-on-write snapshot of the parent and sends what it returns
// through a pipe; it ends with _exit, so the parent's atexit handlers, destructors and buffered
// output do not run twice (stdout and stderr are flushed before the fork; what the child prints
// itself is flushed before it exits). Only the calling thread exists in the child, so `work`
// must not wait for other threads of the parent, and the caller must be the process's only
// running thread: a lock another thread holds at the fork (the allocator's under
// AddressSanitizer, a stdio stream's) stays taken forever in the child. osvp never forks beside
// another thread: visibility and rendering join their threads before they return, and a study
// runs its parallel runs as processes (analysis/study/study_runner.hpp). The child dies with
// its parent (PR_SET_PDEATHSIG), so a killed parent leaves no solver running.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "solvers/deadline.hpp"
#include "solvers/solution.hpp"

namespace osvp {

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
// seconds past its limit (or interrupted), then kills it.
ChildOutcome run_in_child(const std::function<std::string()>& work, const Deadline& deadline,
                          double grace_seconds);

// The hard deadline of a child: the limit plus 5 % plus 30 ms, inside the promised limit plus
// 10 % plus 50 ms, leaving the rest for the kill, the pipe and the caller's own reporting.
double child_grace_seconds(const Deadline& deadline);

// A back end's whole solve in a child (run_in_child). When the child returns, its Solution as
// it was; otherwise status unknown, bound 0 (always valid: costs are >= 0), no selection and a
// message that says why ("time limit: <what> did not stop in time", "interrupted", or the
// child's failure). `what` names the library in that message.
Solution solve_in_child(const std::function<Solution()>& solve, const Deadline& deadline,
                        const std::string& what);

// Writes all of `bytes` to a file descriptor (retrying short writes and EINTR); false on error.
bool write_all(int fd, const std::string& bytes);

// Solution through the pipe (every field).
std::string encode_solution(const Solution& s);
Solution decode_solution(const std::string& bytes);

// Plain-data serialization for the pipe (same binary on both ends, so raw bytes are enough).
class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const T& v : values) put(v);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Reads what ByteWriter wrote; throws std::runtime_error on a short or malformed message.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail();
    std::vector<T> out;
    out.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) out.push_back(get<T>());
    return out;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - pos_) fail();
  }
  [[noreturn]] static void fail();
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace osvp
