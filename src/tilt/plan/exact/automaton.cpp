// The automaton of the exact solver (see automaton.hpp).
#include "tilt/plan/exact/automaton.hpp"

namespace tilt::plan::exact {

Automaton build_automaton(const Engine& engine) {
  const World& w = engine.world();
  Automaton A;
  A.n = w.free_count();
  auto dirs = w.directions();
  A.dirs.assign(dirs.begin(), dirs.end());
  A.letters = static_cast<int>(A.dirs.size());
  const auto n = static_cast<std::size_t>(A.n);
  A.words = n ? (n + 63) / 64 : 1;
  A.next.resize(n * A.letters);
  for (int a = 0; a < A.letters; ++a)
    for (std::size_t c = 0; c < n; ++c) {
      const std::int32_t g = w.free_cells()[c];
      A.next[a * n + c] = w.dense(engine.lone_move(g, A.dirs[a]));
    }
  // Preimages in CSR form, indexed by a * n + t.
  A.pre_begin.assign(n * A.letters + 1, 0);
  for (std::size_t k = 0; k < n * A.letters; ++k) {
    const std::size_t a = k / n;
    ++A.pre_begin[a * n + static_cast<std::size_t>(A.next[k]) + 1];
  }
  for (std::size_t k = 1; k < A.pre_begin.size(); ++k) A.pre_begin[k] += A.pre_begin[k - 1];
  A.pre.resize(n * A.letters);
  {
    std::vector<std::int32_t> fill(A.pre_begin.begin(), A.pre_begin.end() - 1);
    for (std::size_t k = 0; k < n * A.letters; ++k) {
      const std::size_t a = k / n, c = k % n;
      A.pre[fill[a * n + static_cast<std::size_t>(A.next[k])]++] = static_cast<std::int32_t>(c);
    }
  }
  if (n > 0 && A.words <= Automaton::max_chunk_words) {
    constexpr std::size_t bits = Automaton::chunk_bits, values = std::size_t{1} << bits;
    const std::size_t W = A.words, chunks = W * 64 / bits;
    A.chunk_image.assign(static_cast<std::size_t>(A.letters) * chunks * values * W, 0);
    for (int a = 0; a < A.letters; ++a)
      for (std::size_t b = 0; b < chunks; ++b)
        for (std::size_t v = 1; v < values; ++v) {
          std::uint64_t* row = A.chunk_image.data() + ((static_cast<std::size_t>(a) * chunks + b) * values + v) * W;
          for (std::size_t bit = 0; bit < bits; ++bit) {
            const std::size_t c = b * bits + bit;
            if (!((v >> bit) & 1u) || c >= n) continue;
            const auto t = static_cast<std::size_t>(A.next[static_cast<std::size_t>(a) * n + c]);
            row[t >> 6] |= std::uint64_t{1} << (t & 63);
          }
        }
  }
  return A;
}

void set_target(Automaton& A, std::int32_t dense_cell) {
  const auto n = static_cast<std::size_t>(A.n);
  A.cell = dense_cell;
  A.to_cell.assign(n, inf16);
  std::vector<std::int32_t> queue = {dense_cell};
  A.to_cell[static_cast<std::size_t>(dense_cell)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t t = queue[head];
    for (int a = 0; a < A.letters; ++a) {
      const std::size_t k = static_cast<std::size_t>(a) * n + static_cast<std::size_t>(t);
      for (auto i = A.pre_begin[k]; i < A.pre_begin[k + 1]; ++i) {
        const std::int32_t c = A.pre[static_cast<std::size_t>(i)];
        if (A.to_cell[static_cast<std::size_t>(c)] != inf16) continue;
        A.to_cell[static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(A.to_cell[static_cast<std::size_t>(t)] + 1);
        queue.push_back(c);
      }
    }
  }
}

}  // namespace tilt::plan::exact
