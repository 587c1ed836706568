#include "solvers/solve_in_child.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "instances/base/byte_message.hpp"

namespace osvp {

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
                                        child_grace_seconds(deadline), "the solver process");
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
