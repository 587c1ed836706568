// Memory guards for readers: a header may not claim more items than the rest of the file can hold.
//
// A corrupt or hostile header ("10^12 rows") must be rejected before anything is allocated, so
// every count is bounded by the bytes left in the file divided by the smallest text one item can
// take (e.g. "1 " for an index).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "instances/base/text_reader.hpp"

namespace osvp {

// Largest number of columns any reader accepts (views or sets), far above any real instance.
inline constexpr std::int64_t kMaxColumns = std::int64_t{1} << 22;  // rail4284 has 1.1M

// Largest sum of all column costs: 2^53, below which sums of integer costs are exact doubles.
// Costs near 1e308 are finite one by one but their sums overflow to infinity (and crash the LP
// and MIP back ends), so a reader refuses the cost that takes the total past this bound.
inline constexpr double kMaxTotalCost = 9007199254740992.0;

// Adds `cost`, just read by `reader`, to `total`; fails at the reader's line once the total
// exceeds kMaxTotalCost.
void add_to_total_cost(TextReader& reader, double cost, double& total);

// Reads a non-negative count of items that each take at least `min_bytes_per_item` bytes of the
// rest of the file (0: items need not appear in the file, bounded by `hard_max` only).
std::int64_t read_count(TextReader& reader, std::string_view what, std::size_t min_bytes_per_item,
                        std::int64_t hard_max = 2147483647);

}  // namespace osvp
