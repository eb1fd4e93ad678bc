// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: a list of candidate pairs (i, j, periodic image) kept as a byte
// stream of variable-length deltas, ~3-4 B per pair instead of 20 (3D). The
// candidate list is a cache that sits in memory for the whole step, solver
// included, while it is read only at the detection (peak memory).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nscd::detail {

template<int Dim> class PackedPairs {
 public:
  // Pair: any struct with int i, j and std::array<int, Dim> image. Order kept.
  template<class Pair> void assign(const std::vector<Pair>& pairs) {
    std::size_t size = 0;  // exact size first: a doubled buffer would cost more than the pass
    encode(pairs, [&](std::uint8_t) { ++size; });
    std::vector<std::uint8_t>().swap(bytes_);
    bytes_.reserve(size);
    encode(pairs, [&](std::uint8_t b) { bytes_.push_back(b); });
    count_ = pairs.size();
  }

  // f(pair) for every pair, in the order given to assign.
  template<class Pair, class F> void forEach(F&& f) const {
    const std::uint8_t* p = bytes_.data();
    Pair pair{};
    std::int64_t previous = 0;
    for (std::size_t k = 0; k < count_; ++k) {
      const std::uint64_t head = get(p);
      pair.i = static_cast<int>(previous + unzig(head >> 1));
      previous = pair.i;
      pair.j = static_cast<int>(pair.i + unzig(get(p)));
      for (int d = 0; d < Dim; ++d) pair.image[d] = (head & 1) ? static_cast<int>(unzig(get(p))) : 0;
      f(static_cast<const Pair&>(pair));
    }
  }

  std::size_t size() const { return count_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  void clear() {
    std::vector<std::uint8_t>().swap(bytes_);
    count_ = 0;
  }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t count_ = 0;

  static std::uint64_t zig(std::int64_t x) { return (static_cast<std::uint64_t>(x) << 1) ^ static_cast<std::uint64_t>(x >> 63); }
  static std::int64_t unzig(std::uint64_t u) { return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1); }
  template<class Put> static void put(std::uint64_t u, Put& out) {
    while (u >= 0x80) {
      out(static_cast<std::uint8_t>(u | 0x80));
      u >>= 7;
    }
    out(static_cast<std::uint8_t>(u));
  }
  static std::uint64_t get(const std::uint8_t*& p) {
    std::uint64_t u = 0;
    for (int shift = 0;; shift += 7) {
      const std::uint8_t b = *p++;
      u |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return u;
    }
  }
  // per pair: (zig(i - previous i) << 1 | has image), zig(j - i), [zig(image[d]) ...]
  template<class Pair, class Put> static void encode(const std::vector<Pair>& pairs, Put out) {
    std::int64_t previous = 0;
    for (const Pair& pair : pairs) {
      bool image = false;
      for (int d = 0; d < Dim; ++d) image = image || pair.image[d] != 0;
      put(zig(std::int64_t(pair.i) - previous) << 1 | std::uint64_t(image), out);
      put(zig(std::int64_t(pair.j) - pair.i), out);
      if (image)
        for (int d = 0; d < Dim; ++d) put(zig(pair.image[d]), out);
      previous = pair.i;
    }
  }
};

}  // namespace nscd::detail
