// instances/base/child_process.hpp and byte_message.hpp: several children at once, their
// messages, their exit statuses, and the kill of a child still running.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "instances/base/byte_message.hpp"
#include "instances/base/child_process.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

// Reads every child to the end of its pipe, polling them together; returns their statuses.
std::vector<int> finish_all(std::vector<ChildProcess>& children) {
  std::vector<int> status(children.size(), -1);
  std::vector<bool> open(children.size(), true);
  for (std::size_t left = children.size(); left > 0;) {
    std::vector<const ChildProcess*> polled;
    std::vector<std::size_t> which;
    for (std::size_t k = 0; k < children.size(); ++k)
      if (open[k]) {
        polled.push_back(&children[k]);
        which.push_back(k);
      }
    const std::vector<bool> ready = wait_readable(polled, 50);
    for (std::size_t r = 0; r < ready.size(); ++r) {
      const std::size_t k = which[r];
      if (!ready[r] || children[k].read_some()) continue;
      status[k] = children[k].wait();
      EXPECT_EQ(children[k].pid(), -1);
      open[k] = false;
      --left;
    }
  }
  return status;
}

TEST(ChildProcess, SeveralChildrenSendTheirMessagesAndExitStatuses) {
  std::vector<ChildProcess> children;
  children.emplace_back(
      [] {
        ByteWriter w;
        w.put<std::int32_t>(-7);
        w.put_vector(std::vector<double>{0.5, 2.25});
        w.put_string("seven");
        return w.take();
      },
      ChildProcess::Group::kOwn);
  children.emplace_back([]() -> std::string { throw std::runtime_error("no"); },
                        ChildProcess::Group::kParents);
  children.emplace_back([]() -> std::string { throw Interrupted(); }, ChildProcess::Group::kOwn);
  children.emplace_back([] { return std::string(200000, 'x'); }, ChildProcess::Group::kParents);
  const std::string first_bytes_before = children[0].bytes();
  EXPECT_TRUE(first_bytes_before.empty());
  std::vector<std::string> bytes;
  const std::vector<int> status = [&] {
    // The bytes are read before wait() releases the child; keep them by reading the object.
    std::vector<int> s = finish_all(children);
    for (const ChildProcess& c : children) bytes.push_back(c.bytes());
    return s;
  }();
  ASSERT_EQ(status.size(), 4U);
  EXPECT_TRUE(WIFEXITED(status[0]) && WEXITSTATUS(status[0]) == 0);
  ByteReader r(bytes[0]);
  EXPECT_EQ(r.get<std::int32_t>(), -7);
  EXPECT_EQ(r.get_vector<double>(), (std::vector<double>{0.5, 2.25}));
  EXPECT_EQ(r.get_string(), "seven");
  EXPECT_THROW((void)r.get<std::uint8_t>(), std::runtime_error);  // nothing left
  EXPECT_EQ(WEXITSTATUS(status[1]), kChildThrew);
  EXPECT_EQ(describe_child_exit(status[1], "the test child"),
            "the test child failed with an exception");
  EXPECT_EQ(WEXITSTATUS(status[2]), kChildInterrupted);
  EXPECT_EQ(bytes[3], std::string(200000, 'x'));  // more than one pipe buffer
}

TEST(ChildProcess, KillStopsAChildStillRunning) {
  const auto start = std::chrono::steady_clock::now();
  {
    ChildProcess sleeper(
        [] {
          std::this_thread::sleep_for(std::chrono::seconds(30));
          return std::string("late");
        },
        ChildProcess::Group::kOwn);
    const pid_t pid = sleeper.pid();
    ASSERT_GT(pid, 0);
    sleeper.kill();
    EXPECT_EQ(sleeper.pid(), -1);
    EXPECT_NE(::kill(pid, 0), 0);  // reaped: the pid no longer names a process of ours
  }
  {
    ChildProcess dropped(
        [] {
          std::this_thread::sleep_for(std::chrono::seconds(30));
          return std::string("late");
        },
        ChildProcess::Group::kParents);
  }  // the destructor kills and reaps it
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(ChildProcess, MalformedMessagesThrow) {
  ByteWriter w;
  w.put<std::uint64_t>(1000);  // a string length with no bytes behind it
  const std::string bytes = w.take();
  ByteReader r(bytes);
  EXPECT_THROW((void)r.get_string(), std::runtime_error);
}

}  // namespace
}  // namespace osvp
