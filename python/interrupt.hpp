// Ctrl-C during a long call: osvp's interrupt flag, set by SIGINT, raised as KeyboardInterrupt.
//
// Python runs its SIGINT handler only between bytecodes of the main thread, never while a C++
// solve holds the thread, and osvp's back ends poll an std::atomic<bool> instead. So for the
// duration of a call from the main thread, a C-level SIGINT handler that only sets that flag
// replaces Python's (sigaction; restored afterwards); the back ends return promptly, and the
// call then re-delivers the interrupt to Python (PyErr_SetInterrupt), whose handler raises
// KeyboardInterrupt (or whatever the user installed). No thread is started: CBC and Ipopt run in
// forked children (instances/base/child_process.hpp), which must not fork beside other threads.
// Calls from other threads run without an interrupt (Python delivers signals to the main thread
// only), and when SIGINT is ignored (signal.SIG_IGN) it stays ignored.
//
// run_interruptible(work) runs work(flag) with the GIL released; `work` must not touch Python
// objects. Any result of an interrupted call is discarded: KeyboardInterrupt is raised instead.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <csignal>
#include <optional>
#include <type_traits>
#include <utility>

#include "instances/base/error.hpp"

namespace osvp::python {

class SigintScope {
 public:
  SigintScope();  // with the GIL held
  ~SigintScope();
  SigintScope(const SigintScope&) = delete;
  SigintScope& operator=(const SigintScope&) = delete;

  [[nodiscard]] const std::atomic<bool>* flag() const { return flag_; }
  [[nodiscard]] bool interrupted() const { return flag_->load(); }
  // Restores Python's handler and, if SIGINT arrived, raises it in Python (throws
  // py::error_already_set). With the GIL held.
  void finish();

 private:
  bool installed_ = false;
  std::atomic<bool> local_{false};
  const std::atomic<bool>* flag_ = &local_;
  struct sigaction previous_ {};
};

template <class Work>
auto run_interruptible(Work&& work) {
  namespace py = pybind11;
  SigintScope scope;
  using Result = decltype(work(scope.flag()));
  if constexpr (std::is_void_v<Result>) {
    try {
      py::gil_scoped_release release;
      work(scope.flag());
    } catch (const Interrupted&) {
    }
    scope.finish();
  } else {
    std::optional<Result> result;
    try {
      py::gil_scoped_release release;
      result.emplace(work(scope.flag()));
    } catch (const Interrupted&) {
    }
    scope.finish();
    if (!result) throw Interrupted();
    return std::move(*result);
  }
}

}  // namespace osvp::python
