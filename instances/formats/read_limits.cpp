#include "instances/formats/read_limits.hpp"

#include <string>

namespace osvp {

std::int64_t read_count(TextReader& reader, std::string_view what, std::size_t min_bytes_per_item,
                        std::int64_t hard_max) {
  const std::int64_t value = reader.integer(what);
  if (value < 0) reader.fail("negative " + std::string(what) + " " + std::to_string(value));
  if (min_bytes_per_item > 0) {
    const auto fits = static_cast<std::int64_t>(reader.bytes_left() / min_bytes_per_item) + 1;
    if (value > fits)
      reader.fail("header claims " + std::to_string(value) + " " + std::string(what) +
                  ", more than the rest of the file (" + std::to_string(reader.bytes_left()) +
                  " bytes) can hold");
  }
  if (value > hard_max)
    reader.fail(std::string(what) + " " + std::to_string(value) + " exceeds the limit " +
                std::to_string(hard_max));
  return value;
}

void add_to_total_cost(TextReader& reader, double cost, double& total) {
  total += cost;
  if (!(total <= kMaxTotalCost))
    reader.fail(
        "the column costs sum to more than 2^53 = 9007199254740992 (from this cost on); "
        "objectives would overflow or lose precision");
}

}  // namespace osvp
