// Options that several subcommands share, validated the same way everywhere.
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace osvp {

// --seed: a decimal integer 0 .. 2^64 - 1. Checked here because CLI11 reads unsigned options with
// strtoull, which turns "-1" into 2^64 - 1 and "010" into 8 without a word.
CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed,
                             const std::string& description);

}  // namespace osvp
