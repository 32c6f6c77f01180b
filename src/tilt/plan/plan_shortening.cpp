#include "tilt/plan/plan_shortening.hpp"

#include "tilt/plan/merge_words.hpp"

namespace tilt::plan {
namespace {

bool collects(const Engine& engine, Bitset config, const Plan& plan, std::size_t from) {
  for (std::size_t j = from; j < plan.size(); ++j) engine.apply(config, plan[j]);
  return engine.collected(config);
}

// Small particles: replace the tail after the first two-cell configuration by a shortest
// merge word of that pair when that is shorter.
bool replace_two_cell_tail(const Engine& engine, const analysis::PairGraph& pg, const Bitset& start, Plan& plan) {
  Bitset config = start;
  for (std::size_t i = 0; i <= plan.size(); ++i) {
    if (config.count() == 2) {
      const auto a = static_cast<std::int32_t>(config.first());
      const auto b = static_cast<std::int32_t>(config.next(static_cast<std::size_t>(a) + 1));
      const auto d = pg.distance(a, b);
      if (d >= 0 && static_cast<std::size_t>(d) < plan.size() - i) {
        auto word = merge_word(engine, pg, a, b);
        plan.resize(i);
        plan.insert(plan.end(), word.begin(), word.end());
        return true;
      }
      return false;
    }
    if (config.count() < 2 || i == plan.size()) return false;
    engine.apply(config, plan[i]);
  }
  return false;
}

}  // namespace

Plan shorten_plan(const Engine& engine, const Bitset& start, const Plan& input, const Limits& limits,
                  const ShortenOptions& options) {
  const Deadline deadline(limits.max_seconds);
  if (!collects(engine, start, input, 0)) return input;
  Plan plan = input;
  const bool small = !engine.model().large();
  if (small && options.pairs && options.pairs->move() == engine.model().move)
    replace_two_cell_tail(engine, *options.pairs, start, plan);

  // Prefix configurations S_0 .. S_L (S_i before command i). Very long plans with large
  // worlds would need too much memory: then only the tail replacement is done.
  const std::size_t words = start.word_count();
  if (static_cast<double>(plan.size() + 1) * static_cast<double>(words) * 8.0 > 512.0 * (1 << 20)) return plan;
  std::vector<Bitset> prefix;
  const auto rebuild_from = [&](std::size_t i) {
    prefix.resize(plan.size() + 1);
    if (i == 0) prefix[0] = start;
    for (std::size_t j = i; j < plan.size(); ++j) {
      prefix[j + 1] = prefix[j];
      engine.apply(prefix[j + 1], plan[j]);
    }
  };
  rebuild_from(0);

  for (std::size_t pass = 0; pass < options.max_passes; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (deadline.expired()) return plan;
      for (std::size_t len = std::min(options.max_segment, plan.size() - i); len >= 1; --len) {
        // Try plan' = plan[0, i) + plan[i + len, L).
        bool ok = false;
        if (small) {
          Bitset t = prefix[i];
          std::size_t j = i + len;
          for (std::size_t steps = 0;; ++steps) {
            if (t.subset_of(prefix[j]) && t.any()) {
              ok = true;
              break;
            }
            if (j == plan.size()) {
              ok = engine.collected(t);
              break;
            }
            if (steps >= options.window) break;
            engine.apply(t, plan[j++]);
          }
        } else {
          ok = collects(engine, prefix[i], plan, i + len);
        }
        if (ok) {
          plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(i), plan.begin() + static_cast<std::ptrdiff_t>(i + len));
          rebuild_from(i);
          improved = true;
          len = std::min(options.max_segment, plan.size() - i) + 1;  // retry at i
          if (len == 1) break;
        }
      }
    }
    if (small && options.pairs && options.pairs->move() == engine.model().move &&
        replace_two_cell_tail(engine, *options.pairs, start, plan)) {
      rebuild_from(0);
      improved = true;
    }
    if (!improved) break;
  }
  return plan;
}

}  // namespace tilt::plan
