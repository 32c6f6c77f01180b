#include "tilt/plan/merge_words.hpp"

#include <stdexcept>

namespace tilt::plan {

Plan merge_word(const Engine& engine, const analysis::PairGraph& pg, std::int32_t a, std::int32_t b) {
  Plan word;
  auto dist = pg.distance(a, b);
  if (dist <= 0) return word;
  const auto dirs = engine.world().directions();
  while (a != b) {
    bool stepped = false;
    for (auto d : dirs) {
      const auto na = engine.lone_move(a, d), nb = engine.lone_move(b, d);
      if (pg.distance(na, nb) == dist - 1) {
        word.push_back(d);
        a = na;
        b = nb;
        --dist;
        stepped = true;
        break;
      }
    }
    if (!stepped) throw std::logic_error("merge_word: pair graph distances are inconsistent with the engine");
  }
  return word;
}

std::vector<std::int32_t> dense_cells(const World& world, const Bitset& config) {
  std::vector<std::int32_t> out;
  out.reserve(config.count());
  config.for_each([&](std::size_t i) { out.push_back(world.dense(static_cast<std::int32_t>(i))); });
  return out;
}

ClosestMerge closest_merge(const analysis::PairGraph& pg, const std::vector<std::int32_t>& cells) {
  ClosestMerge best;
  for (std::size_t x = 0; x < cells.size(); ++x) {
    for (std::size_t y = x + 1; y < cells.size(); ++y) {
      const auto d = pg.distance_dense(cells[x], cells[y]);
      if (d < 0 || (best.distance >= 0 && d >= best.distance)) continue;
      best = {cells[x], cells[y], d};
      if (d == 1) return best;
    }
  }
  return best;
}

std::int32_t max_merge_distance(const analysis::PairGraph& pg, const std::vector<std::int32_t>& cells) {
  std::int32_t best = 0;
  for (std::size_t x = 0; x < cells.size(); ++x)
    for (std::size_t y = x + 1; y < cells.size(); ++y) {
      const auto d = pg.distance_dense(cells[x], cells[y]);
      if (d < 0) return -1;
      best = std::max(best, d);
    }
  return best;
}

}  // namespace tilt::plan
