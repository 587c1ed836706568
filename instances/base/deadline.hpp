// Wall-clock limit plus the interrupt flag, checked in every stage's loops.
//
// A Deadline is started at construction; expired() is true once `limit_seconds` of steady-clock
// time have passed or the interrupt flag (Ctrl-C, set by a signal handler) is set. Every call is
// O(1) and reads the flag with a relaxed load: the flag only ever goes from false to true, and a
// stage that sees it one check late stops one step late, nothing worse.
#pragma once

#include <atomic>
#include <chrono>
#include <limits>

#include "instances/base/error.hpp"

namespace osvp {

class Deadline {
 public:
  explicit Deadline(double limit_seconds = std::numeric_limits<double>::infinity(),
                    const std::atomic<bool>* interrupt = nullptr)
      : start_(std::chrono::steady_clock::now()), limit_(limit_seconds), interrupt_(interrupt) {}

  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  [[nodiscard]] double remaining() const { return limit_ - elapsed(); }
  [[nodiscard]] double limit() const { return limit_; }
  [[nodiscard]] bool interrupted() const {
    return interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed);
  }
  [[nodiscard]] bool expired() const { return interrupted() || elapsed() >= limit_; }
  [[nodiscard]] const std::atomic<bool>* interrupt_flag() const { return interrupt_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_;
  const std::atomic<bool>* interrupt_;
};

// Throws Interrupted when `interrupt` is set (a null flag is never set): what a stage calls
// between two steps that must not be cut short, e.g. before it writes outputs.
inline void throw_if_interrupted(const std::atomic<bool>* interrupt) {
  if (interrupt != nullptr && interrupt->load()) throw Interrupted();
}

}  // namespace osvp
