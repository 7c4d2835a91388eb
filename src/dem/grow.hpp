// grow_to: resize a vector that is reused from step to step or search to search.
// Rationale: such a vector's size changes by a little at a time; vector::resize's own growth
// doubles the capacity on the first extra element. Growing by an eighth keeps the storage (no
// fresh pages to fault in at every search) without holding twice what is needed.
#pragma once
#include <cstddef>

namespace dem {

template <class V>
void grow_to(V& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.resize(n);
}

}  // namespace dem
