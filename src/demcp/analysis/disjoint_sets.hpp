// SPDX-License-Identifier: MIT
// Union-find over n items (union by size, path halving), in buffers sized once: reset and join
// allocate nothing, so the run's checks can use it at every record (integrity.hpp) and the
// localisation analysis over any mask of elements (localisation.hpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace demcp {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n);
  void reset();  // every item a set of its own
  void join(std::uint32_t a, std::uint32_t b);
  std::uint32_t root(std::uint32_t e);
  bool is_root(std::uint32_t e) const { return parent_[e] == e; }
  std::uint32_t root_size(std::uint32_t r) const { return size_[r]; }  // valid for a root
  std::size_t items() const { return parent_.size(); }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

}  // namespace demcp
