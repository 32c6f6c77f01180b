#pragma once
// A fixed-size bitset with value semantics, == and a hash: the configuration type of the
// fast engine (one bit per grid cell, see world.hpp for why grid cells and not free cells).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace tilt {

/// Fixed-size bit vector; usable directly as a hash-set key.
class Bitset {
 public:
  Bitset() = default;
  /// `bits` zero bits.
  explicit Bitset(std::size_t bits) : bits_(bits), words_((bits + 63) / 64, 0) {}

  /// Number of bits.
  std::size_t size() const { return bits_; }
  /// Number of 64-bit words.
  std::size_t word_count() const { return words_.size(); }
  /// Raw words (bits past size() are always zero).
  const std::uint64_t* words() const { return words_.data(); }
  /// Mutable raw words; callers keep bits past size() zero.
  std::uint64_t* words() { return words_.data(); }

  /// Whether bit i is set.
  bool test(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  /// Sets bit i.
  void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  /// Clears bit i.
  void reset(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  /// Clears every bit.
  void clear() { std::fill(words_.begin(), words_.end(), 0); }
  /// Number of set bits.
  std::size_t count() const {
    std::size_t n = 0;
    for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  /// Whether any bit is set.
  bool any() const {
    for (auto w : words_)
      if (w) return true;
    return false;
  }
  /// Index of the lowest set bit, or size() when none.
  std::size_t first() const { return next(0); }
  /// Index of the lowest set bit >= i, or size() when none.
  std::size_t next(std::size_t i) const {
    if (i >= bits_) return bits_;
    std::size_t w = i >> 6;
    std::uint64_t cur = words_[w] & (~std::uint64_t{0} << (i & 63));
    while (true) {
      if (cur) return (w << 6) + static_cast<std::size_t>(std::countr_zero(cur));
      if (++w >= words_.size()) return bits_;
      cur = words_[w];
    }
  }
  /// Calls f(i) for every set bit, in increasing order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t w = 0; w < words_.size(); ++w) {
      std::uint64_t cur = words_[w];
      while (cur) {
        f((w << 6) + static_cast<std::size_t>(std::countr_zero(cur)));
        cur &= cur - 1;
      }
    }
  }
  /// Indices of the set bits, increasing.
  std::vector<std::size_t> indices() const {
    std::vector<std::size_t> out;
    for_each([&](std::size_t i) { out.push_back(i); });
    return out;
  }

  Bitset& operator&=(const Bitset& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= o.words_[i];
    return *this;
  }
  Bitset& operator|=(const Bitset& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] |= o.words_[i];
    return *this;
  }
  /// this &= ~o
  Bitset& and_not(const Bitset& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= ~o.words_[i];
    return *this;
  }
  /// Whether every set bit of this is set in o.
  bool subset_of(const Bitset& o) const {
    for (std::size_t i = 0; i < words_.size(); ++i)
      if (words_[i] & ~o.words_[i]) return false;
    return true;
  }
  friend bool operator==(const Bitset&, const Bitset&) = default;

  /// 64-bit hash of the contents.
  std::size_t hash() const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ bits_;
    for (auto w : words_) {
      h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<std::size_t>(h ^ (h >> 33));
  }

 private:
  std::size_t bits_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace tilt

template <>
struct std::hash<tilt::Bitset> {
  std::size_t operator()(const tilt::Bitset& b) const noexcept { return b.hash(); }
};
