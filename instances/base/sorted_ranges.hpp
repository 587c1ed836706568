// Merging two sorted ranges without repeats, in O(|a| + |b|).
#pragma once

#include <cstddef>
#include <span>

namespace osvp {

// Calls only_a(x) for every x of a not in b and only_b(x) for every x of b not in a, in
// increasing order. A swap of columns u and v changes the coverage of exactly these rows of u
// and v (std::set_symmetric_difference does not say which side).
template <class T, class OnlyA, class OnlyB>
void for_each_in_one_only(std::span<const T> a, std::span<const T> b, OnlyA&& only_a,
                          OnlyB&& only_b) {
  std::size_t i = 0, k = 0;
  while (i < a.size() && k < b.size()) {
    if (a[i] < b[k]) {
      only_a(a[i++]);
    } else if (b[k] < a[i]) {
      only_b(b[k++]);
    } else {
      ++i;
      ++k;
    }
  }
  for (; i < a.size(); ++i) only_a(a[i]);
  for (; k < b.size(); ++k) only_b(b[k]);
}

}  // namespace osvp
