#include "tilt/plan/plan_shortening.hpp"

#include <algorithm>
#include <iterator>
#include <vector>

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

// Small particles: configurations as sorted cell lists while sparse (most of a plan runs
// with few occupied cells, where this is far cheaper than whole-grid bitsets), as the
// engine's grid bitsets while dense (more than `dense_per_word` cells per 64-bit word: the
// bitset is then smaller, and one word-parallel engine step replaces a pass over the list).
using Cells = std::vector<std::int32_t>;

Cells to_cells(const Bitset& b) {
  Cells out;
  out.reserve(b.count());
  b.for_each([&](std::size_t i) { out.push_back(static_cast<std::int32_t>(i)); });
  return out;
}

// Buffers of the list steps, reused from step to step.
struct StepScratch {
  Cells moved, merged;
};

// One command on a sorted list. Discrete moves shift every movable cell (the engine's
// bitset, 1 bit per grid cell, where the neighbour tables take 4 bytes) by the same grid
// offset and leave the blocked ones: two sorted runs, merged in one linear pass that also
// drops the cells two particles now share (std::inplace_merge and std::unique before:
// 83 % of the fast heuristic's time on leafBWbig, most of it in the merge's buffer handling).
// Maximal moves (slides) do not keep the order: sort.
void step_cells(const Engine& engine, Cells& c, Direction d, StepScratch& scratch) {
  if (engine.model().maximal()) {
    for (auto& x : c) x = engine.slide(x, d);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return;
  }
  const std::uint64_t* movable = engine.movable(d).words();
  const auto shift = static_cast<std::int32_t>(engine.shift(d));
  // Branch-free: whether a cell moves is a coin toss for the branch predictor.
  if (shift == 1 || shift == -1) {
    // A step along the grid's rows keeps the order (cells move by at most one index), and
    // two cells that now share one are neighbours in the list: one pass, in place.
    std::size_t n = 0;
    std::int32_t prev = -1;  // cells are >= 0
    for (std::size_t k = 0; k < c.size(); ++k) {
      const auto u = static_cast<std::size_t>(c[k]);
      const auto y = c[k] + static_cast<std::int32_t>((movable[u >> 6] >> (u & 63)) & 1u) * shift;
      c[n] = y;
      n += y != prev;
      prev = y;
    }
    c.resize(n);
    return;
  }
  auto& moved = scratch.moved;
  moved.resize(c.size());
  std::size_t kept = 0, nm = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto x = c[k];
    const auto u = static_cast<std::size_t>(x);
    const auto go = static_cast<std::size_t>((movable[u >> 6] >> (u & 63)) & 1u);
    moved[nm] = x + shift;
    c[kept] = x;
    nm += go;
    kept += go ^ 1u;
  }
  moved.resize(nm);
  auto& out = scratch.merged;
  out.resize(kept + moved.size());
  std::size_t i = 0, j = 0, n = 0;
  while (i < kept && j < moved.size()) {
    const auto a = c[i], b = moved[j];
    out[n++] = a < b ? a : b;
    i += a <= b;
    j += b <= a;
  }
  while (i < kept) out[n++] = c[i++];
  while (j < moved.size()) out[n++] = moved[j++];
  out.resize(n);
  c.swap(out);
}

// Dense form above this many cells per 64-bit word (on the leaf 0.5 to 8 all cost the
// same within noise: the sparse tail of a plan dominates; 2 keeps the bitsets smaller than
// the lists they replace).
constexpr double dense_per_word = 2.0;
inline bool dense_enough(std::size_t count, std::size_t words) { return static_cast<double>(count) > dense_per_word * static_cast<double>(words); }

// A configuration in one of the two forms above; never grows (small particles only merge).
class Config {
 public:
  Config() = default;
  /// `dense` decides the form (callers pass count > dense_per_word * words and no sticky target).
  Config(const Bitset& b, bool dense) : dense_(dense), count_(b.count()) {
    if (dense_)
      bits_ = b;
    else
      cells_ = to_cells(b);
  }
  std::size_t size() const { return count_; }
  /// Bytes held (the bitset's words or the list's cells).
  std::size_t bytes() const { return bits_.word_count() * 8 + cells_.capacity() * sizeof(std::int32_t); }
  /// Rough cost of one step, for the deadline watch.
  std::size_t work() const { return dense_ ? bits_.word_count() : count_; }
  /// Applies one command; switches to the list form once sparse.
  void step(const Engine& engine, Direction d, StepScratch& scratch) {
    if (!dense_) {
      step_cells(engine, cells_, d, scratch);
      count_ = cells_.size();
      return;
    }
    engine.apply(bits_, d);
    count_ = bits_.count();
    if (!dense_enough(count_, bits_.word_count())) {
      cells_ = to_cells(bits_);
      bits_ = Bitset();
      dense_ = false;
    }
  }
  bool dense() const { return dense_; }
  const Cells& cells() const { return cells_; }
  /// Whether `t` is a subset of this configuration.
  bool contains(const Config& t) const {
    if (t.count_ > count_) return false;
    if (dense_ && t.dense_) {
      const auto* a = bits_.words();
      const auto* b = t.bits_.words();
      for (std::size_t j = 0, n = bits_.word_count(); j < n; ++j)
        if (b[j] & ~a[j]) return false;
      return true;
    }
    if (dense_) {
      for (auto x : t.cells_)
        if (!bits_.test(static_cast<std::size_t>(x))) return false;
      return true;
    }
    if (t.dense_) return false;  // |t| > dense bound >= |this|: cannot happen after the count test
    return std::includes(cells_.begin(), cells_.end(), t.cells_.begin(), t.cells_.end());
  }
  /// Whether cell x is occupied.
  bool test(std::int32_t x) const {
    return dense_ ? bits_.test(static_cast<std::size_t>(x)) : std::binary_search(cells_.begin(), cells_.end(), x);
  }
  /// out = the cells of this configuration that `other` does not hold, sorted.
  void minus(const Config& other, Cells& out) const {
    out.clear();
    if (!dense_ && !other.dense_) {
      std::set_difference(cells_.begin(), cells_.end(), other.cells_.begin(), other.cells_.end(), std::back_inserter(out));
    } else if (!dense_) {
      for (auto x : cells_)
        if (!other.test(x)) out.push_back(x);
    } else {
      bits_.for_each([&](std::size_t i) {
        if (!other.test(static_cast<std::int32_t>(i))) out.push_back(static_cast<std::int32_t>(i));
      });
    }
  }

 private:
  bool dense_ = false;
  std::size_t count_ = 0;
  Bitset bits_;
  Cells cells_;
};

// Membership in the sparse configurations that trials compare against, bit-parallel: a
// ring of grid bitsets, one per prefix index in use (a trial reads at most max_segment +
// window + 1 consecutive ones), each filled from the list when first asked for and
// cleared over the words it used when its slot is reused or the configuration is rebuilt.
class Membership {
 public:
  Membership(std::size_t grid, std::size_t slots) : grid_(grid), slots_(slots), of_(slots, none), span_(slots) {}
  /// Whether cell x is in `c`, the configuration prefix[j].
  bool test(std::size_t j, const Config& c, std::int32_t x) {
    if (c.dense()) return c.test(x);
    const std::size_t k = j % slots_;
    if (of_[k] != j) fill(k, j, c);
    const auto u = static_cast<std::size_t>(x);
    return (bits_[k].words()[u >> 6] >> (u & 63)) & 1u;
  }
  /// Forgets the configurations after prefix index i (they are being rebuilt).
  void forget_after(std::size_t i) {
    for (std::size_t k = 0; k < of_.size(); ++k)
      if (of_[k] != none && of_[k] > i) clear(k);
  }

 private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  void clear(std::size_t k) {
    if (of_[k] != none && span_[k].second > span_[k].first)
      std::fill(bits_[k].words() + span_[k].first, bits_[k].words() + span_[k].second, std::uint64_t{0});
    of_[k] = none;
  }
  void fill(std::size_t k, std::size_t j, const Config& c) {
    if (bits_.empty()) bits_.assign(slots_, Bitset(grid_));  // allocated when first needed
    clear(k);
    const auto& cells = c.cells();
    for (auto x : cells) bits_[k].set(static_cast<std::size_t>(x));
    span_[k] = cells.empty() ? std::pair<std::size_t, std::size_t>{0, 0}
                             : std::pair<std::size_t, std::size_t>{static_cast<std::size_t>(cells.front()) >> 6,
                                                                    (static_cast<std::size_t>(cells.back()) >> 6) + 1};
    of_[k] = j;
  }
  std::size_t grid_, slots_;
  std::vector<Bitset> bits_;
  std::vector<std::size_t> of_;
  std::vector<std::pair<std::size_t, std::size_t>> span_;
};

// Reads the deadline (and the stop flag) only after about `every` units of work (cells
// stepped), so the check costs nothing on small configurations and stops big ones within
// milliseconds.
class Watch {
 public:
  Watch(const Deadline& deadline, const std::atomic<bool>* stop) : deadline_(deadline), stop_(stop) {}
  /// Adds `units` of work; whether the deadline has passed (sticky once true).
  bool tick(std::size_t units) {
    work_ += units + 1;
    if (work_ < every) return stopped_;
    work_ = 0;
    return expired();
  }
  /// Reads the clock now.
  bool expired() {
    if (deadline_.expired() || (stop_ && stop_->load(std::memory_order_relaxed))) stopped_ = true;
    return stopped_;
  }
  bool stopped() const { return stopped_; }

 private:
  static constexpr std::size_t every = std::size_t{1} << 15;
  const Deadline& deadline_;
  const std::atomic<bool>* stop_;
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
  std::vector<Config> prefix;
  StepScratch scratch;
  // The world's sticky targets absorb particles in the engine but not in the list steps
  // (which follow the original lists' semantics): keep the list form there.
  const bool may_be_dense =
      !engine.sticky() && dense_enough(start.count(), start.word_count());
  // prefix[0, built) are the configurations after the first 0, 1, ... steps of the plan; the
  // later ones are computed only when a trial reaches them. A deletion at step i makes only
  // those after i stale: recomputing the whole rest of the plan after each deletion (as
  // before) cost deletions x plan length steps — most of the post-optimisation's time on
  // the 10^5-cell worlds — for the same configurations.
  std::size_t built = 0;
  Membership member(start.size(), options.max_segment + options.window + 2);
  // Bytes the configurations hold. Above options.max_prefix_bytes the ones behind the trial
  // position are freed (a trial never reads them) and every pass rebuilds them from the
  // start: the same plan, one more replay per pass.
  std::size_t held = 0;
  bool free_behind = false;
  const auto put = [&](std::size_t j, Config c) {
    held -= prefix[j].bytes();
    prefix[j] = std::move(c);
    held += prefix[j].bytes();
  };
  const auto rebuild_from = [&](std::size_t i) {
    member.forget_after(i);
    for (std::size_t j = plan.size() + 1; j < prefix.size(); ++j) held -= prefix[j].bytes();
    prefix.resize(plan.size() + 1);
    if (i == 0) put(0, Config(start, may_be_dense));
    built = std::min(built, i + 1);
    built = std::max<std::size_t>(built, 1);
  };
  // Makes prefix[0, k] valid; false when the deadline stopped it (the caller must then return
  // the plan as it is, which collects).
  const auto ensure = [&](std::size_t k) {
    for (; built <= k; ++built) {
      if (watch.tick(prefix[built - 1].work())) return false;
      held -= prefix[built].bytes();
      prefix[built] = prefix[built - 1];  // into the old storage: no allocation per step
      prefix[built].step(engine, plan[built - 1], scratch);
      held += prefix[built].bytes();
    }
    return true;
  };
  rebuild_from(0);
  Cells excess;
  Config t;
  for (std::size_t pass = 0; pass < options.max_passes; ++pass) {
    ++report.passes;
    if (free_behind && pass > 0) {
      rebuild_from(0);  // prefix[0] was freed: rebuilt, and the rest lazily from it
    }
    bool improved = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (watch.expired()) return plan;
      if ((i & 15) == 0) show(options, pass, i, plan.size());
      // Trials from here on read prefix[i] and later only.
      if (!free_behind && held > options.max_prefix_bytes) {
        free_behind = true;
        for (std::size_t j = 0; j < i; ++j) put(j, Config());
      }
      if (free_behind && i > 0) put(i - 1, Config());
      // A trial at i reads prefix[i] .. prefix[i + max_segment + window] at most.
      if (!ensure(std::min(plan.size(), i + options.max_segment + options.window))) return plan;
      for (std::size_t len = std::min(options.max_segment, plan.size() - i); len >= 1; --len) {
        // Try plan' = plan[0, i) + plan[i + len, L): proved when the shortened run's
        // configuration t is a subset of the original one at the same suffix. Only the cells
        // of t outside the original configuration are followed (`excess`): motion is
        // pointwise, so a cell inside prefix[j] stays inside prefix[j'] for every later j'.
        // The trial therefore costs the excess cells, not the whole swarm (leafBWbig and
        // maze512: most of the fast heuristic's time went into stepping swarms of 10^3-10^4
        // cells of which a few differed). `inside`: some cell of t lay inside (t then has
        // one there for good, besides any excess cell).
        bool ok = false;
        std::size_t spent = 0;
        std::size_t j = i + len;
        // A dense swarm, or a sparse one of which more than half lies outside: stepped whole
        // (dense: one word-parallel step), compared with an early exit at the first cell
        // outside (a failing comparison usually stops early). Measured on leafBWbig and
        // maze512 (whole process, CPU s): always whole 7.8 and 17.2, excess-only for every
        // sparse swarm 9.9 and 14.1, this rule 7.9 and 14.5 (same plans).
        if (prefix[i].dense()) excess.clear();
        else prefix[i].minus(prefix[j], excess);
        if (prefix[i].dense() || 2 * excess.size() > prefix[i].size()) {
          t = prefix[i];
          for (std::size_t steps = 0;; ++steps) {
            if (watch.tick(t.work())) return plan;
            if (prefix[j].contains(t)) {
              ok = true;
              break;
            }
            if (j == plan.size()) {
              ok = t.size() <= 1;
              break;
            }
            if (steps >= options.window) break;
            if (options.max_trial_work && (spent += t.work()) > options.max_trial_work) break;
            t.step(engine, plan[j++], scratch);
          }
        } else {
          bool inside = excess.size() < prefix[i].size();
          for (std::size_t steps = 0;; ++steps) {
            if (watch.tick(excess.size())) return plan;
            if (excess.empty()) {
              ok = true;
              break;
            }
            if (j == plan.size()) {  // t collects iff it is one cell
              ok = !inside && excess.size() <= 1;
              break;
            }
            if (steps >= options.window) break;
            if (options.max_trial_work && (spent += excess.size()) > options.max_trial_work) break;
            step_cells(engine, excess, plan[j++], scratch);
            const auto before = excess.size();
            std::erase_if(excess, [&](std::int32_t x) { return member.test(j, prefix[j], x); });
            inside = inside || excess.size() < before;
          }
        }
        if (ok) {
          plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(i), plan.begin() + static_cast<std::ptrdiff_t>(i + len));
          report.deleted += len;
          rebuild_from(i);  // the shortened plan is proved; only the prefixes after i are stale
          if (!ensure(std::min(plan.size(), i + options.max_segment + options.window))) return plan;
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
        rebuild_from(0);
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
  Watch watch(deadline, options.stop);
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

Plan splice_plans(const Engine& engine, const Bitset& start, const Plan& a, const Plan& b, const Limits& limits,
                  const std::atomic<bool>* stop) {
  const Deadline deadline(limits.max_seconds);
  const auto halted = [&] { return deadline.expired() || (stop && stop->load(std::memory_order_relaxed)); };
  const World& world = engine.world();
  const double bytes = static_cast<double>(a.size() + b.size() + 2) * static_cast<double>(start.word_count()) * 8.0;
  if (engine.model().large() || engine.sticky() || bytes > static_cast<double>(max_splice_mb) * (1 << 20)) return a;
  // c[i]: the configuration after a's first i commands.
  std::vector<Bitset> c(a.size() + 1, start);
  for (std::size_t i = 0; i < a.size(); ++i) {
    c[i + 1] = c[i];
    engine.apply(c[i + 1], a[i]);
  }
  Bitset end_b = start;
  engine.apply(end_b, b);
  if (c.back().count() != 1 || end_b.count() != 1) return a;
  // p[j]: the cells from which b[j, end) ends on b's final cell.
  std::vector<Bitset> p(b.size() + 1, end_b);
  for (std::size_t j = b.size(); j-- > 0;) {
    if ((j & 63) == 0 && halted()) return a;
    p[j] = Bitset(start.size());
    for (auto q : world.free_cells())
      if (p[j + 1].test(static_cast<std::size_t>(engine.lone_move(q, b[j])))) p[j].set(static_cast<std::size_t>(q));
  }
  // The best single jump from a into b: shortest i + (|b| - j) with c[i] inside p[j];
  // (|a|, |b|) and (0, 0) always qualify. A plan spliced with itself starts at (0, 0).
  std::size_t best = std::min(a.size(), b.size()), bi = a.size() <= b.size() ? a.size() : 0,
              bj = a.size() <= b.size() ? b.size() : 0;
  if (a == b) {
    bi = 0;
    bj = 0;
  } else {
    for (std::size_t i = 0; i <= a.size() && i < best; ++i) {
      if ((i & 15) == 0 && halted()) break;
      // Only j > i + |b| - best can give a shorter plan; the largest j that fits is the best for this i.
      const std::size_t lo = i + b.size() + 1 > best ? i + b.size() + 1 - best : 0;
      for (std::size_t j = b.size() + 1; j-- > lo;) {
        if (c[i].subset_of(p[j])) {
          best = i + b.size() - j;
          bi = i;
          bj = j;
          break;
        }
      }
    }
  }
  // Then along b from bj, greedily: jump ahead to the furthest m' whose preimage holds the
  // configuration reached (deleting b[m, m')), else take the next letter.
  Plan out(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(bi));
  Bitset x = c[bi];
  for (std::size_t m = bj; m < b.size();) {
    if ((m & 15) == 0 && halted()) {
      out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(m), b.end());
      return out;
    }
    std::size_t to = m;
    for (std::size_t j = b.size(); j > m; --j) {
      if (x.subset_of(p[j])) {
        to = j;
        break;
      }
    }
    if (to > m) {
      m = to;
      continue;
    }
    engine.apply(x, b[m]);
    out.push_back(b[m]);
    ++m;
  }
  return out;
}

}  // namespace tilt::plan
