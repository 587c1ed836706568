// Exit codes of the `osvp` command (documented in docs/cli.md).
#pragma once

namespace osvp::exit_code {

inline constexpr int kSuccess = 0;
inline constexpr int kInputError = 1;  // bad file, flag value or parameter (one-line message)
inline constexpr int kUsageError = 2;  // unknown flag, missing argument
inline constexpr int kNoSolution = 3;  // the back end found no solution and proved nothing
inline constexpr int kInfeasible = 4;  // proved infeasible
inline constexpr int kCheckFailed =
    5;  // verify: the solution violates the instance; or an internal check failed
inline constexpr int kInternalError = 70;  // a bug in osvp
inline constexpr int kInterrupted = 130;   // Ctrl-C; no output written

}  // namespace osvp::exit_code
