#include "tilt/plan/beam.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

#include "tilt/plan/fast_popcount.hpp"
#include "tilt/plan/merge_words.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace tilt::plan {
namespace {

// out = pre(t, d) for discrete moves in one pass: out[q] = (t[q + s] & movable[q]) | (t[q] & still[q])
// (bits shifted in from outside are zero). The loops are branch-free in their bulk, so the
// compiler vectorises them (the earlier shift-then-mask version, two branchy passes, was a
// third of the beam's time).
void preimage_discrete(const std::uint64_t* t, const std::uint64_t* m, const std::uint64_t* st, std::uint64_t* out,
                       std::size_t n, std::int64_t s) {
  const std::size_t qw = static_cast<std::size_t>(s >= 0 ? s : -s) >> 6;
  const unsigned r = static_cast<unsigned>((s >= 0 ? s : -s) & 63);
  std::size_t j = 0;
  if (s >= 0) {  // out[j] takes bits from t[j + qw] and t[j + qw + 1]
    if (r == 0) {
      for (; j + qw < n; ++j) out[j] = (t[j + qw] & m[j]) | (t[j] & st[j]);
    } else {
      for (; j + qw + 1 < n; ++j) out[j] = ((t[j + qw] >> r | t[j + qw + 1] << (64 - r)) & m[j]) | (t[j] & st[j]);
      if (j + qw < n) {
        out[j] = ((t[j + qw] >> r) & m[j]) | (t[j] & st[j]);
        ++j;
      }
    }
    for (; j < n; ++j) out[j] = t[j] & st[j];
  } else {  // out[j] takes bits from t[j - qw] and t[j - qw - 1]
    for (; j < qw && j < n; ++j) out[j] = t[j] & st[j];
    if (r == 0) {
      for (; j < n; ++j) out[j] = (t[j - qw] & m[j]) | (t[j] & st[j]);
    } else {
      if (j < n) {
        out[j] = ((t[j - qw] << r) & m[j]) | (t[j] & st[j]);
        ++j;
      }
      for (; j < n; ++j) out[j] = ((t[j - qw] << r | t[j - qw - 1] >> (64 - r)) & m[j]) | (t[j] & st[j]);
    }
  }
}

// A word buffer that grows without zero-filling (std::vector would write every word of a
// 400 MB child buffer before the first expansion, unchecked by the deadline; the kernels
// write each word before reading it).
class WordBuffer {
 public:
  std::uint64_t* data() { return data_.get(); }
  const std::uint64_t* data() const { return data_.get(); }
  std::size_t capacity() const { return capacity_; }
  /// Makes room for n words; old contents are lost when it grows.
  void reserve_words(std::size_t n) {
    if (n <= capacity_) return;
    data_.reset(new std::uint64_t[n]);
    capacity_ = n;
  }

 private:
  std::unique_ptr<std::uint64_t[]> data_;
  std::size_t capacity_ = 0;
};

// Preimages of cell sets under one command, for small particles.
class Preimage {
 public:
  explicit Preimage(const Engine& engine) : engine_(engine), world_(engine.world()) {
    const auto n = static_cast<std::size_t>(world_.grid_size());
    words_ = (n + 63) / 64;
    maximal_ = engine.model().maximal();
    const std::int64_t w = world_.width(), plane = std::int64_t{world_.width()} * world_.height();
    const std::int64_t shift[6] = {-w, w, -1, 1, -plane, plane};
    for (auto d : world_.directions()) {
      const auto k = static_cast<std::size_t>(d);
      shift_[k] = shift[k];
      movable_[k] = Bitset(n);
      still_[k] = Bitset(n);
      for (auto c : world_.free_cells()) {
        if (world_.neighbour(c, d) != no_cell)
          movable_[k].set(static_cast<std::size_t>(c));
        else
          still_[k].set(static_cast<std::size_t>(c));
      }
      if (maximal_) {
        // Cells grouped by where they slide to: pre(T) = union of the groups of T's cells.
        std::vector<std::vector<std::int32_t>> groups(n);
        for (auto c : world_.free_cells()) groups[static_cast<std::size_t>(engine.slide(c, d))].push_back(c);
        for (auto c : world_.free_cells()) {
          auto& g = groups[static_cast<std::size_t>(c)];
          if (g.empty()) continue;
          front_[k].push_back(c);
          group_begin_[k].push_back(static_cast<std::int32_t>(group_cells_[k].size()));
          group_cells_[k].insert(group_cells_[k].end(), g.begin(), g.end());
        }
        group_begin_[k].push_back(static_cast<std::int32_t>(group_cells_[k].size()));
      }
    }
  }
  std::size_t words() const { return words_; }
  /// out = pre(t, d); both arrays of words() words.
  void apply(const std::uint64_t* t, Direction d, std::uint64_t* out) const {
    const auto k = static_cast<std::size_t>(d);
    if (!maximal_) {
      preimage_discrete(t, movable_[k].words(), still_[k].words(), out, words_, shift_[k]);
      return;
    }
    std::memset(out, 0, words_ * 8);
    const auto& fronts = front_[k];
    for (std::size_t g = 0; g < fronts.size(); ++g) {
      const auto f = static_cast<std::size_t>(fronts[g]);
      if (!((t[f >> 6] >> (f & 63)) & 1u)) continue;
      for (auto i = group_begin_[k][g]; i < group_begin_[k][g + 1]; ++i) {
        const auto c = static_cast<std::size_t>(group_cells_[k][static_cast<std::size_t>(i)]);
        out[c >> 6] |= std::uint64_t{1} << (c & 63);
      }
    }
  }

 private:
  const Engine& engine_;
  const World& world_;
  std::size_t words_ = 0;
  bool maximal_ = false;
  std::int64_t shift_[6] = {};
  Bitset movable_[6], still_[6];
  std::vector<std::int32_t> front_[6], group_begin_[6], group_cells_[6];
};

// What the beam needs of a new preimage, in one pass over its words: whether it differs
// from its parent, its size, how many start cells it covers, and a hash for the duplicate
// table (four independent multiply-rotate lanes, so the pass is not one long dependency
// chain; murmur's finaliser mixes them).
struct ChildStats {
  bool changed = false;
  std::size_t size = 0, covered = 0;
  std::uint64_t hash = 0;
};

inline std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

template <class Popcount>
inline __attribute__((always_inline)) ChildStats child_stats_body(const std::uint64_t* c, const std::uint64_t* p,
                                                                  const std::uint64_t* s, std::size_t n, Popcount pc) {
  constexpr std::uint64_t m = 0xff51afd7ed558ccdull;
  std::uint64_t diff = 0, h[4] = {0x9e3779b97f4a7c15ull, 0xc2b2ae3d27d4eb4full, 0x165667b19e3779f9ull,
                                   0x27d4eb2f165667c5ull};
  std::size_t cnt = 0, cov = 0, j = 0;
  for (; j + 4 <= n; j += 4) {
    for (std::size_t k = 0; k < 4; ++k) {
      const std::uint64_t v = c[j + k];
      diff |= v ^ p[j + k];
      cnt += pc(v);
      cov += pc(v & s[j + k]);
      h[k] = rotl((h[k] ^ v) * m, 29);
    }
  }
  for (; j < n; ++j) {
    const std::uint64_t v = c[j];
    diff |= v ^ p[j];
    cnt += pc(v);
    cov += pc(v & s[j]);
    h[0] = rotl((h[0] ^ v) * m, 29);
  }
  std::uint64_t x = h[0] ^ rotl(h[1], 16) ^ rotl(h[2], 32) ^ rotl(h[3], 48) ^ n;
  x ^= x >> 33;
  x *= m;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return {diff != 0, cnt, cov, x};
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("popcnt"))) ChildStats child_stats_hw(const std::uint64_t* c, const std::uint64_t* p,
                                                            const std::uint64_t* s, std::size_t n) {
  return child_stats_body(c, p, s, n, [](std::uint64_t v) { return static_cast<std::size_t>(__builtin_popcountll(v)); });
}
#endif

ChildStats child_stats(const std::uint64_t* c, const std::uint64_t* p, const std::uint64_t* s, std::size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (detail::has_popcnt()) return child_stats_hw(c, p, s, n);
#endif
  return child_stats_body(c, p, s, n, [](std::uint64_t v) { return static_cast<std::size_t>(std::popcount(v)); });
}


// The wide beam's plan is usually about this share of the narrow one's depth (leaf: 732 of
// 1,209); the skip rule in beam_collect_shortened uses it to estimate the wide run's time.
constexpr double wide_depth_share = 0.5;

// The fast heuristic's cap on one deletion trial of the post-optimisation (cells stepped):
// same plans on the leaf, the 21 paper maps, Boston, bootybay, den312d, warehouse and
// maze512 as without it, maze512's post-optimisation ~1.4x and bootybay's ~2x faster
// (2^14 cost maze512 9 moves).
constexpr std::size_t fast_trial_work = std::size_t{1} << 16;

}  // namespace

PlanResult beam_collect(const Engine& engine, const Bitset& start, const Limits& limits, const BeamOptions& options) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  PlanResult result;
  result.algorithm = "beam";
  result.strategy = "backward_preimage";
  const auto finish = [&](Status s, StopReason why, std::string_view note) {
    return finished(result, s, why, note, deadline.elapsed());
  };
  // Which of the two halted the search: the stop flag (the caller's, or the budget's in
  // scope) or the time.
  const auto halt_reason = [&] {
    return deadline.stopped() || (options.stop && options.stop->load(std::memory_order_relaxed)) ? StopReason::Stopped
                                                                                                   : StopReason::Time;
  };
  // The deadline or the caller's stop flag; `why` names which, for the note.
  const auto halted = [&] { return deadline.expired() || (options.stop && options.stop->load(std::memory_order_relaxed)); };
  const auto why = [&](const std::string& where) {
    return (deadline.expired() ? "time limit reached " : "stopped on request ") + where;
  };
  if (engine.model().large()) return finish(Status::LimitReached, StopReason::DiedOut, "backward beam search is for small particles only");
  const std::size_t need = start.count();
  result.lower_bound = need > 1 ? 1 : 0;
  if (need == 0 || (need == 1 && (!options.cell || start.test(static_cast<std::size_t>(*options.cell))))) {
    result.has_plan = true;
    return finish(Status::Found, StopReason::None, "");
  }

  const Preimage pre(engine);
  // Setting up costs O(grid) per command and seed; on 10^5-cell grids that is noticeable.
  if (halted()) return finish(Status::LimitReached, halt_reason(), why("while setting up the beam"));
  const std::size_t W = pre.words();
  std::size_t width = std::max<std::size_t>(1, options.width);
  const auto bytes_for = [&](std::size_t b) { return static_cast<double>(b) * 5.0 * static_cast<double>(W) * 8.0 + 64.0 * b; };
  if (limits.max_memory_mb && bytes_for(width) > static_cast<double>(limits.max_memory_mb) * (1 << 20)) {
    const auto fit = static_cast<std::size_t>(static_cast<double>(limits.max_memory_mb) * (1 << 20) / bytes_for(1));
    if (fit < 1) return finish(Status::LimitReached, StopReason::Memory, "memory limit too small for one beam entry");
    result.note = "width lowered from " + std::to_string(width) + " to " + std::to_string(fit) + " by the memory limit";
    width = fit;
  }
  const std::size_t max_depth = options.max_depth ? options.max_depth : 4 * static_cast<std::size_t>(world.free_count()) + 64;

  // Seed: the requested cell, or the `width` cells with the largest one-step preimages
  // (|pre({c}, d)| = number of cells q with q·d = c, counted in one sweep per command).
  std::vector<std::int32_t> seeds;
  if (options.cell) {
    seeds.push_back(*options.cell);
  } else {
    std::vector<std::size_t> best(static_cast<std::size_t>(world.grid_size()), 0), count(best.size());
    for (auto d : world.directions()) {
      std::fill(count.begin(), count.end(), 0);
      for (auto q : world.free_cells()) ++count[static_cast<std::size_t>(engine.lone_move(q, d))];
      for (auto c : world.free_cells())
        best[static_cast<std::size_t>(c)] = std::max(best[static_cast<std::size_t>(c)], count[static_cast<std::size_t>(c)]);
    }
    std::vector<std::pair<std::size_t, std::int32_t>> scored;
    scored.reserve(static_cast<std::size_t>(world.free_count()));
    for (auto c : world.free_cells()) scored.emplace_back(best[static_cast<std::size_t>(c)], c);
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < scored.size() && i < width; ++i) seeds.push_back(scored[i].second);
  }
  if (halted()) return finish(Status::LimitReached, halt_reason(), why("while choosing the seeds"));
  // width x grid/8 bytes of single-cell sets (100 MB on a 512 x 512 grid): filled in
  // pieces, with the clock read between them.
  std::vector<std::uint64_t> cur;
  cur.reserve(seeds.size() * W);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if ((i & 63) == 63 && halted()) return finish(Status::LimitReached, halt_reason(), why("while setting up the seeds"));
    const auto c = static_cast<std::size_t>(seeds[i]);
    cur.insert(cur.end(), W, 0);
    cur[i * W + (c >> 6)] |= std::uint64_t{1} << (c & 63);
  }
  std::size_t cur_count = seeds.size();

  struct Link {
    std::uint32_t parent;
    std::uint8_t letter;
  };
  std::vector<std::vector<Link>> levels;
  const auto dirs = world.directions();
  WordBuffer next;
  std::vector<std::uint32_t> table;  // open addressing over child indices (+1; 0 = empty)
  std::vector<std::uint64_t> hashes;
  std::vector<Link> links;
  std::vector<std::size_t> covered, sizes, order;
  const std::uint64_t* s = start.words();

  const auto stopped_at = [&](std::size_t depth, std::size_t p) {
    return why("at depth " + std::to_string(depth) + " (" + std::to_string(p) + " of " + std::to_string(cur_count) +
               " sets expanded)");
  };
  std::size_t best_cover = 0;  // most start cells covered by a kept set so far
  const auto show = [&](std::size_t depth) {
    if (!options.progress) return;
    ProgressState st;
    st.nodes = result.nodes_expanded;
    st.depth = depth;
    st.lower = result.lower_bound;
    st.note = "width " + std::to_string(width) + ", best set covers " + std::to_string(best_cover) + "/" +
              std::to_string(need) + " start cells";
    options.progress->update(st);
  };
  if (options.progress) options.progress->finish();  // a new run: the next update draws at once
  for (std::size_t depth = 1; depth <= max_depth; ++depth) {
    if (halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, 0));
    show(depth);
    if (limits.max_horizon && depth > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
    const std::size_t cap = cur_count * dirs.size();
    next.reserve_words(cap * W);
    std::size_t tsize = 1;
    while (tsize < 2 * cap) tsize <<= 1;
    table.assign(tsize, 0);
    hashes.resize(cap);
    links.resize(cap);
    covered.resize(cap);
    sizes.resize(cap);
    std::size_t made = 0;
    std::int64_t goal = -1;
    for (std::size_t p = 0; p < cur_count && goal < 0; ++p) {
      if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
        return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
      // One expansion costs a few passes over the grid's words: read the clock every time
      // on big grids, every 64 expansions on small ones.
      if ((W >= 256 || (p & 63) == 0) && halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, p));
      if ((p & (W >= 256 ? 15 : 255)) == 0) show(depth);  // Progress reads its clock every 64 calls
      ++result.nodes_expanded;
      const std::uint64_t* parent = cur.data() + p * W;
      for (auto d : dirs) {
        std::uint64_t* child = next.data() + made * W;
        pre.apply(parent, d, child);
        const auto st = child_stats(child, parent, s, W);
        if (!st.changed) continue;
        const std::size_t size = st.size;
        if (size == 0) continue;
        const auto h = st.hash;
        std::size_t slot = static_cast<std::size_t>(h) & (tsize - 1);
        bool dup = false;
        while (table[slot]) {
          const auto other = table[slot] - 1;
          if (hashes[other] == h && std::memcmp(next.data() + other * W, child, W * 8) == 0) {
            dup = true;
            break;
          }
          slot = (slot + 1) & (tsize - 1);
        }
        if (dup) continue;
        table[slot] = static_cast<std::uint32_t>(made + 1);
        hashes[made] = h;
        links[made] = {static_cast<std::uint32_t>(p), static_cast<std::uint8_t>(d)};
        covered[made] = st.covered;
        sizes[made] = size;
        if (covered[made] == need) {
          goal = static_cast<std::int64_t>(made);
          ++made;
          break;
        }
        ++made;
      }
    }
    if (goal >= 0) {
      // Walk back: the letters from the deepest preimage step to the first are the plan.
      Plan plan;
      plan.push_back(static_cast<Direction>(links[static_cast<std::size_t>(goal)].letter));
      std::size_t idx = links[static_cast<std::size_t>(goal)].parent;
      for (std::size_t l = levels.size(); l-- > 0;) {
        plan.push_back(static_cast<Direction>(levels[l][idx].letter));
        idx = levels[l][idx].parent;
      }
      Bitset check = start;
      engine.apply(check, plan);
      const bool ok = check.count() == 1 &&
                      (!options.cell || check.test(static_cast<std::size_t>(*options.cell)));
      if (!ok) throw std::logic_error("beam_collect: backward plan does not collect forwards");
      result.plan = std::move(plan);
      result.has_plan = true;
      result.peak_memory_mb = std::max<std::uint64_t>(result.peak_memory_mb,
                                                      (next.capacity() + cur.capacity()) * 8 >> 20);
      return finish(Status::Found, StopReason::None, "");
    }
    if (made == 0) return finish(Status::LimitReached, StopReason::DiedOut, "the beam died out (every preimage empty or unchanged)");
    // Selecting and copying the kept sets moves width x grid/8 bytes: not after the deadline.
    if (halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, cur_count));
    // Keep the best `width`: largest |P| + cover_weight * |P & start|, then most covered, then first made.
    order.resize(made);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const double wgt = options.cover_weight;
    const auto better = [&](std::size_t a, std::size_t b) {
      const double sa = static_cast<double>(sizes[a]) + wgt * static_cast<double>(covered[a]);
      const double sb = static_cast<double>(sizes[b]) + wgt * static_cast<double>(covered[b]);
      if (sa != sb) return sa > sb;
      if (covered[a] != covered[b]) return covered[a] > covered[b];
      return a < b;
    };
    if (made > width) {
      std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width), order.end(), better);
      order.resize(width);
    }
    std::sort(order.begin(), order.end(), better);
    std::vector<Link> kept(order.size());
    cur.resize(order.size() * W);
    for (std::size_t i = 0; i < order.size(); ++i) {
      kept[i] = links[order[i]];
      std::memcpy(cur.data() + i * W, next.data() + order[i] * W, W * 8);
    }
    cur_count = order.size();
    for (auto i : order) best_cover = std::max(best_cover, covered[i]);
    levels.push_back(std::move(kept));
    result.peak_memory_mb = std::max<std::uint64_t>(
        result.peak_memory_mb, ((next.capacity() + cur.capacity()) * 8 + levels.size() * width * sizeof(Link)) >> 20);
  }
  return finish(Status::LimitReached, StopReason::DiedOut, "depth limit reached");
}

std::size_t greedy_width(const World& world) {
  const auto words = std::max<std::size_t>(1, (static_cast<std::size_t>(world.grid_size()) + 63) / 64);
  return std::clamp(greedy_word_budget / words, greedy_beam_width, greedy_max_width);
}

PlanResult beam_collect_shortened(const Engine& engine, const Bitset& start, const Limits& limits,
                                  const BeamOptions& options) {
  const Deadline clock(0);
  const bool narrow = options.fast.value_or(options.width <= greedy_beam_width);
  const auto until = [&](double share) {  // the limits, with `share` of the time that is left
    Limits l = limits;
    if (limits.max_seconds > 0) l.max_seconds = std::max(0.01, share * (limits.max_seconds - clock.elapsed()));
    return l;
  };
  std::string notes;
  const auto say = [&](const std::string& n) { notes += (notes.empty() ? "" : "; ") + n; };
  const std::string quick_name = "the width-" + std::to_string(greedy_beam_width) + " beam";
  // A wide beam first runs the narrow one (about 1/250 of its work on the leaf): its plan is
  // the fallback when a limit stops the wide search, and the shorter raw plan is the one
  // post-optimised.
  PlanResult quick;
  if (!narrow) {
    BeamOptions qo = options;
    qo.width = greedy_beam_width;
    quick = beam_collect(engine, start, limits, qo);
    if (quick.has_plan)
      say(quick_name + " run first: " + std::to_string(quick.plan.size()) + " moves in " +
          std::to_string(quick.seconds) + " s");
  }
  bool limited = false;
  PlanResult r;
  // Under a time limit, skip the wide beam when even half the narrow run's depth at the
  // wide width would not fit into the time left (every depth costs `width` expansions of
  // the same price): the time is better spent post-optimising the narrow plan.
  const double wide_estimate =
      quick.seconds * static_cast<double>(options.width) / static_cast<double>(greedy_beam_width) * wide_depth_share;
  const double left = limits.max_seconds - clock.elapsed();
  if (quick.has_plan && limits.max_seconds > 0 && wide_estimate > left) {
    say("width-" + std::to_string(options.width) + " beam skipped: about " + std::to_string(wide_estimate) +
        " s expected, " + std::to_string(std::max(0.0, left)) + " s left (time limit reached before it could run)");
    r = std::move(quick);
    r.note.clear();
    limited = true;
  } else if (!narrow && limits.max_seconds > 0 && left <= 0) {
    // The narrow run used up the time without a plan: nothing is left to start the wide one.
    r = std::move(quick);
  } else {
    // With a fallback in hand, keep a tenth of the time for post-optimising it.
    r = beam_collect(engine, start, until(quick.has_plan ? 0.9 : 1.0), options);
    r.nodes_expanded += quick.nodes_expanded;
    r.peak_memory_mb = std::max(r.peak_memory_mb, quick.peak_memory_mb);
    if (quick.has_plan && (!r.has_plan || quick.plan.size() < r.plan.size())) {
      if (!r.has_plan) {
        // A beam that died out hit no limit: the narrow plan then simply stands (Found).
        limited = r.status == Status::LimitReached && r.stop_reason != StopReason::DiedOut;
        r.note += (r.note.empty() ? "" : "; ") + ("returning the plan of " + quick_name);
      } else {
        r.note += (r.note.empty() ? "" : "; ") + (quick_name + " was shorter (" + std::to_string(quick.plan.size()) +
                                                  " < " + std::to_string(r.plan.size()) + ")");
      }
      r.plan = std::move(quick.plan);
      r.has_plan = true;
    }
  }
  if (narrow) {
    r.algorithm = "greedy";
    r.strategy = "backward";
  }
  if (!r.note.empty()) say(r.note);
  r.note = std::move(notes);
  if (r.has_plan && !options.cell) {
    const auto before = r.plan.size();
    ShortenOptions so;
    so.progress = options.progress;
    so.stop = options.stop;
    if (narrow) {  // the fast heuristic: a lighter post-optimisation (leaf: 1,125 moves in 0.4 s of
      so.window = 96;  // shortening; window 48 with segments up to 6 gave 1,157, the full pass 1,121 in 1.5 s)
      so.max_passes = 2;
      so.max_segment = 3;
      so.max_trial_work = fast_trial_work;
    }
    ShortenReport report;
    r.plan = shorten_plan(engine, start, r.plan, until(1.0), so, &report);
    std::string what = "post-optimisation " + std::to_string(before) + " -> " + std::to_string(r.plan.size());
    if (report.stopped_by_limit) {
      what = "time limit reached during the " + what;
      limited = true;
    }
    if (r.plan.size() < before || report.stopped_by_limit) r.note += (r.note.empty() ? "" : "; ") + what;
  }
  if (r.has_plan && limited) {
    // A plan stopped by a limit says which itself (the wide beam's reason, else the clock).
    const bool stopped = clock.stopped() || (options.stop && options.stop->load(std::memory_order_relaxed));
    const StopReason why = stopped ? StopReason::Stopped
                           : r.stop_reason != StopReason::None && r.stop_reason != StopReason::DiedOut ? r.stop_reason
                                                                                                        : StopReason::Time;
    r.conclude(Status::LimitReached, why, "", clock.elapsed());
  } else {
    r.conclude(r.has_plan ? Status::Found : r.status, "", clock.elapsed());
  }
  return r;
}

}  // namespace tilt::plan
