// A back end's whole solve in a child process (instances/base/child_process.hpp), for libraries
// that check their time limits too rarely (CBC, Ipopt): the caller gets control back within the
// limit plus child_grace_seconds, with the child's Solution or, without it, what it knows.
#pragma once

#include <functional>
#include <string>

#include "instances/base/child_process.hpp"
#include "instances/base/deadline.hpp"
#include "solvers/solution.hpp"

namespace osvp {

// When the child returns, its Solution as it was; otherwise status unknown, bound 0 (always
// valid: costs are >= 0), no selection and a message that says why ("time limit: <what> did not
// stop in time", "interrupted", or the child's failure). `what` names the library in that message.
Solution solve_in_child(const std::function<Solution()>& solve, const Deadline& deadline,
                        const std::string& what);

// Solution through the pipe (every field), as a message of instances/base/byte_message.hpp.
std::string encode_solution(const Solution& s);
Solution decode_solution(const std::string& bytes);

}  // namespace osvp
