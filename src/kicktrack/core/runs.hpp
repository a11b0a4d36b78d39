#pragma once
// Runs of consecutive samples: the maximal index ranges [begin, end) over which a per-sample
// predicate holds (a mask's set bits, a still phase, a clipped interval).

#include <cstddef>

namespace kt {

/// Calls f(begin, end) for each maximal run [begin, end) within [from, to) where is_set(k)
/// holds, in increasing order. A run is cut at `to`.
template <class IsSet, class F>
void for_each_run(std::size_t from, std::size_t to, IsSet&& is_set, F&& f) {
  for (std::size_t k = from; k < to;) {
    if (!is_set(k)) {
      ++k;
      continue;
    }
    std::size_t end = k + 1;
    while (end < to && is_set(end)) ++end;
    f(k, end);
    k = end;
  }
}

}  // namespace kt
