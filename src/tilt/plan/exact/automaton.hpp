#pragma once
// Internal to the exact solver (small particles): the world as a deterministic automaton
// whose states are the free cells (dense indices) and whose letters are the commands, and
// configurations as bitsets over the free cells (`words` 64-bit words), which is what the
// merge-distance tables and the search index by.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/plan/fast_popcount.hpp"

namespace tilt::plan::exact {

constexpr std::uint16_t inf16 = 0xFFFF;  // "never" in the 16-bit distance tables
constexpr std::uint64_t no_bound = std::numeric_limits<std::uint64_t>::max();

inline std::uint64_t mib(std::uint64_t bytes) { return (bytes + (1u << 20) - 1) >> 20; }

/// The small-particle automaton over dense free-cell indices.
struct Automaton {
  int n = 0;                                 // free cells
  int letters = 0;                           // commands
  std::size_t words = 1;                     // 64-bit words of a configuration
  std::vector<Direction> dirs;               // letter -> command
  std::vector<std::int32_t> next;            // next[a * n + c]
  std::vector<std::int32_t> pre_begin, pre;  // CSR preimages: letter a, cell t
  // Images by chunks of chunk_bits cells (worlds of up to max_chunk_words words):
  // chunk_image[((a * chunks + b) * 2^chunk_bits + v) * words ...] = the image under letter
  // a of the cells whose bits are v in chunk b of a configuration. One image is then an OR
  // of `chunks` rows kept in registers, where the loop over particles ORs each target bit
  // into memory, one after the other. Four-bit chunks were as fast as bytes and leave the
  // caches to the merge-distance tables.
  static constexpr std::size_t chunk_bits = 4, max_chunk_words = 5;
  std::vector<std::uint64_t> chunk_image;
  std::vector<std::uint16_t> to_cell;  // distance of a lone particle to the asked cell
  std::int32_t cell = -1;              // dense index of the asked cell, or -1

  std::int32_t step(int a, std::int32_t c) const { return next[static_cast<std::size_t>(a) * n + c]; }
  std::uint64_t memory_bytes() const {
    return next.capacity() * 4 + pre.capacity() * 4 + pre_begin.capacity() * 4 + to_cell.capacity() * 2 +
           chunk_image.capacity() * 8;
  }
};

/// The engine's world as an automaton (lone-particle moves of the engine's model).
Automaton build_automaton(const Engine& engine);

/// Asks for collection in dense cell `dense_cell`: the distances of a lone particle to it.
void set_target(Automaton& A, std::int32_t dense_cell);

template <class F>
void for_each_bit(const std::uint64_t* w, std::size_t words, F&& f) {
  for (std::size_t k = 0; k < words; ++k) {
    std::uint64_t cur = w[k];
    while (cur) {
      f(static_cast<std::int32_t>((k << 6) + static_cast<std::size_t>(std::countr_zero(cur))));
      cur &= cur - 1;
    }
  }
}

/// The cells of a configuration, ascending, into `out` (cleared first).
inline void cells_of(const std::uint64_t* w, std::size_t words, std::vector<std::int32_t>& out) {
  out.clear();
  for_each_bit(w, words, [&](std::int32_t c) { out.push_back(c); });
}

template <std::size_t W>
void image_by_chunks(const Automaton& A, int a, const std::uint64_t* in, std::uint64_t* out) {
  constexpr std::size_t bits = Automaton::chunk_bits, values = std::size_t{1} << bits, per_word = 64 / bits;
  std::uint64_t acc[W] = {};
  const std::uint64_t* rows = A.chunk_image.data() + static_cast<std::size_t>(a) * W * per_word * values * W;
  for (std::size_t k = 0; k < W; ++k)
    for (std::size_t b = 0; b < per_word; ++b) {
      const std::uint64_t* row = rows + ((k * per_word + b) * values + ((in[k] >> (bits * b)) & (values - 1))) * W;
      for (std::size_t x = 0; x < W; ++x) acc[x] |= row[x];
    }
  std::copy(acc, acc + W, out);
}

/// The image of configuration `in` under letter a (words = A.words).
inline void image(const Automaton& A, int a, const std::uint64_t* in, std::uint64_t* out, std::size_t words) {
  if (!A.chunk_image.empty()) {
    switch (words) {
      case 1: return image_by_chunks<1>(A, a, in, out);
      case 2: return image_by_chunks<2>(A, a, in, out);
      case 3: return image_by_chunks<3>(A, a, in, out);
      case 4: return image_by_chunks<4>(A, a, in, out);
      case 5: return image_by_chunks<5>(A, a, in, out);
      default: break;
    }
  }
  std::fill(out, out + words, 0);
  const std::int32_t* nx = A.next.data() + static_cast<std::size_t>(a) * A.n;
  for_each_bit(in, words, [&](std::int32_t c) {
    const std::int32_t t = nx[c];
    out[t >> 6] |= std::uint64_t{1} << (t & 63);
  });
}

/// Whether the configuration is collected (into the asked cell, when there is one).
inline bool is_goal(const Automaton& A, const std::uint64_t* w, std::size_t words) {
  const std::size_t c = detail::popcount_words(w, words);
  if (c == 0) return true;
  if (c > 1) return false;
  if (A.cell < 0) return true;
  return (w[A.cell >> 6] >> (A.cell & 63)) & 1u;
}

}  // namespace tilt::plan::exact
