#include "tilt/plan/plan_shortening.hpp"

#include <algorithm>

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

// Small particles: configurations as sorted cell lists (sparse; most of a plan runs with
// few occupied cells, where this is far cheaper than whole-grid bitsets).
using Cells = std::vector<std::int32_t>;

Cells to_cells(const Bitset& b) {
  Cells out;
  b.for_each([&](std::size_t i) { out.push_back(static_cast<std::int32_t>(i)); });
  return out;
}

void step_cells(const Engine& engine, Cells& c, Direction d) {
  for (auto& x : c) x = small_step(engine, x, d);
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
}

// Reads the deadline only after about `every` units of work (cells stepped), so the check
// costs nothing on small configurations and stops big ones within milliseconds.
class Watch {
 public:
  explicit Watch(const Deadline& deadline) : deadline_(deadline) {}
  /// Adds `units` of work; whether the deadline has passed (sticky once true).
  bool tick(std::size_t units) {
    work_ += units + 1;
    if (work_ < every) return stopped_;
    work_ = 0;
    if (deadline_.expired()) stopped_ = true;
    return stopped_;
  }
  /// Reads the clock now.
  bool expired() {
    if (deadline_.expired()) stopped_ = true;
    return stopped_;
  }
  bool stopped() const { return stopped_; }

 private:
  static constexpr std::size_t every = std::size_t{1} << 15;
  const Deadline& deadline_;
  std::size_t work_ = 0;
  bool stopped_ = false;
};

void show(const ShortenOptions& options, std::size_t pass, std::size_t i, std::size_t length) {
  if (!options.progress) return;
  ProgressState st;
  st.depth = length;
  st.upper = length;
  st.note = "post-optimising: pass " + std::to_string(pass + 1) + " at step " + std::to_string(i) + "/" +
            std::to_string(length);
  options.progress->update(st);
}

Plan shorten_small(const Engine& engine, const Bitset& start, Plan plan, const ShortenOptions& options,
                   Watch& watch, ShortenReport& report) {
  std::vector<Cells> prefix;
  // Recomputes the configurations after step i; false when the deadline stopped it (the
  // prefixes are then incomplete and the caller must return the plan as it is).
  const auto rebuild_from = [&](std::size_t i) {
    prefix.resize(plan.size() + 1);
    if (i == 0) prefix[0] = to_cells(start);
    for (std::size_t j = i; j < plan.size(); ++j) {
      if (watch.tick(prefix[j].size())) return false;
      prefix[j + 1] = prefix[j];
      step_cells(engine, prefix[j + 1], plan[j]);
    }
    return true;
  };
  if (!rebuild_from(0)) return plan;
  Cells t;
  for (std::size_t pass = 0; pass < options.max_passes; ++pass) {
    ++report.passes;
    bool improved = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (watch.expired()) return plan;
      if ((i & 15) == 0) show(options, pass, i, plan.size());
      for (std::size_t len = std::min(options.max_segment, plan.size() - i); len >= 1; --len) {
        // Try plan' = plan[0, i) + plan[i + len, L): proved when the shortened run's
        // configuration is a subset of the original one at the same suffix.
        bool ok = false;
        t = prefix[i];
        std::size_t j = i + len;
        for (std::size_t steps = 0;; ++steps) {
          if (watch.tick(t.size())) return plan;
          if (std::includes(prefix[j].begin(), prefix[j].end(), t.begin(), t.end())) {
            ok = true;
            break;
          }
          if (j == plan.size()) {
            ok = t.size() <= 1;
            break;
          }
          if (steps >= options.window) break;
          step_cells(engine, t, plan[j++]);
        }
        if (ok) {
          plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(i), plan.begin() + static_cast<std::ptrdiff_t>(i + len));
          report.deleted += len;
          if (!rebuild_from(i)) return plan;  // the shortened plan is proved; only the prefixes are stale
          improved = true;
          len = std::min(options.max_segment, plan.size() - i) + 1;  // retry at i
          if (len == 1) break;
        }
      }
    }
    if (options.pairs && options.pairs->move() == engine.model().move) {
      const auto before = plan.size();
      if (replace_two_cell_tail(engine, *options.pairs, start, plan)) {
        report.deleted += before - plan.size();
        if (!rebuild_from(0)) return plan;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return plan;
}

}  // namespace

Plan shorten_plan(const Engine& engine, const Bitset& start, const Plan& input, const Limits& limits,
                  const ShortenOptions& options, ShortenReport* report_out) {
  const Deadline deadline(limits.max_seconds);
  Watch watch(deadline);
  ShortenReport local;
  ShortenReport& report = report_out ? *report_out : local;
  report = {};
  const auto done = [&](Plan p) {
    report.stopped_by_limit = watch.stopped();
    if (options.progress) options.progress->finish();
    return p;
  };
  if (options.progress) options.progress->finish();  // a new phase: the next update draws at once
  if (!collects(engine, start, input, 0)) return done(input);
  Plan plan = input;
  const bool small = !engine.model().large();
  if (small && options.pairs && options.pairs->move() == engine.model().move) {
    const auto before = plan.size();
    if (replace_two_cell_tail(engine, *options.pairs, start, plan)) report.deleted += before - plan.size();
  }
  if (small && start.any()) return done(shorten_small(engine, start, std::move(plan), options, watch, report));

  // Large particles: prefix configurations S_0 .. S_L as bitsets; each deletion is checked
  // by simulating to the end. Very long plans would need too much memory: left as they are.
  const std::size_t words = start.word_count();
  if (static_cast<double>(plan.size() + 1) * static_cast<double>(words) * 8.0 > 512.0 * (1 << 20)) return done(plan);
  std::vector<Bitset> prefix;
  const auto rebuild_from = [&](std::size_t i) {
    prefix.resize(plan.size() + 1);
    if (i == 0) prefix[0] = start;
    for (std::size_t j = i; j < plan.size(); ++j) {
      if (watch.tick(words)) return false;
      prefix[j + 1] = prefix[j];
      engine.apply(prefix[j + 1], plan[j]);
    }
    return true;
  };
  if (!rebuild_from(0)) return done(plan);
  for (std::size_t pass = 0; pass < options.max_passes; ++pass) {
    ++report.passes;
    bool improved = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (watch.expired()) return done(plan);
      if ((i & 15) == 0) show(options, pass, i, plan.size());
      for (std::size_t len = std::min(options.max_segment, plan.size() - i); len >= 1; --len) {
        // Each trial simulates the rest of the plan: the clock is read before each one.
        if (watch.expired()) return done(plan);
        if (collects(engine, prefix[i], plan, i + len)) {
          plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(i), plan.begin() + static_cast<std::ptrdiff_t>(i + len));
          report.deleted += len;
          if (!rebuild_from(i)) return done(plan);
          improved = true;
          len = std::min(options.max_segment, plan.size() - i) + 1;  // retry at i
          if (len == 1) break;
        }
      }
    }
    if (!improved) break;
  }
  return done(plan);
}

}  // namespace tilt::plan
