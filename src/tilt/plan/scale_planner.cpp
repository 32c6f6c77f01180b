// The scale planner (see scale_planner.hpp): merge steps while a command merges, CollectAB
// rounds on a close pair otherwise, then a light post-optimisation and the scale bounds.
#include "tilt/plan/scale_planner.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "tilt/core/components.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/merge_words.hpp"
#include "tilt/plan/plan_shortening.hpp"
#include "tilt/plan/scale_bounds.hpp"

namespace tilt::plan {
namespace {

// Swarms up to this many cells try command sequences before a pair step (4^3 * 3 * 4096
// cell steps at most per try).
constexpr std::size_t lookahead_cells = 4096;

// The swarm during planning: the engine's bitset while it is dense, a list of occupied
// cells (deduplicated with epoch marks) once it has fewer cells than a few grid words.
class Swarm {
 public:
  Swarm(const Engine& engine, const Bitset& start)
      : engine_(engine), dense_(start), mark_(static_cast<std::size_t>(engine.world().grid_size()), 0) {
    count_ = dense_.count();
    sparse_below_ = std::max<std::size_t>(64, 2 * dense_.word_count());  // a cell step costs about two word steps
    maybe_sparsify();
  }
  std::size_t count() const { return count_; }
  bool sparse() const { return sparse_; }

  void apply(Direction d) {
    if (!sparse_) {
      engine_.apply(dense_, d);
      count_ = dense_.count();
      maybe_sparsify();
      return;
    }
    ++epoch_;
    next_.clear();
    for (auto c : cells_) {
      const auto t = engine_.lone_move(c, d);
      if (mark_[static_cast<std::size_t>(t)] == epoch_) continue;
      mark_[static_cast<std::size_t>(t)] = epoch_;
      next_.push_back(t);
    }
    cells_.swap(next_);
    count_ = cells_.size();
  }

  // Occupied cells that command d removes, per command (index = Direction).
  std::array<std::size_t, 6> merges() {
    std::array<std::size_t, 6> m{};
    const World& w = engine_.world();
    if (!sparse_) {
      for (auto d : w.directions()) {
        probe_ = dense_;
        engine_.apply(probe_, d);
        m[static_cast<std::size_t>(d)] = count_ - probe_.count();
      }
      return m;
    }
    // c merges under d iff it moves onto an occupied cell that d does not move.
    for (auto c : cells_)
      for (auto d : w.directions()) {
        const auto t = w.neighbour(c, d);
        if (t != no_cell && mark_[static_cast<std::size_t>(t)] == epoch_ && w.neighbour(t, d) == no_cell)
          ++m[static_cast<std::size_t>(d)];
      }
    return m;
  }

  // The sequence of 2..depth commands with the most cells removed per command
  // (empty when none removes any). Cost 4^depth * depth * k cell steps.
  Plan best_sequence(std::size_t depth) {
    Plan best, seq;
    double best_rate = 0;
    const auto dirs = engine_.world().directions();
    std::vector<std::vector<std::int32_t>> stack(depth + 1);
    stack[0] = cells();
    // Depth-first over sequences; level l holds the cells after seq[0..l).
    const auto recurse = [&](auto&& self, std::size_t l) -> void {
      if (l >= 2) {
        const double rate = static_cast<double>(count_ - stack[l].size()) / static_cast<double>(l);
        if (rate > best_rate) best_rate = rate, best = seq;
      }
      if (l == depth) return;
      for (auto d : dirs) {
        ++probe_epoch_;
        auto& out = stack[l + 1];
        out.clear();
        for (auto c : stack[l]) {
          const auto t = engine_.lone_move(c, d);
          if (probe_mark_[static_cast<std::size_t>(t)] == probe_epoch_) continue;
          probe_mark_[static_cast<std::size_t>(t)] = probe_epoch_;
          out.push_back(t);
        }
        seq.push_back(d);
        self(self, l + 1);
        seq.pop_back();
      }
    };
    if (probe_mark_.empty()) probe_mark_.assign(mark_.size(), 0);
    recurse(recurse, 0);
    return best;
  }

  std::vector<std::int32_t> cells() const {
    if (sparse_) return cells_;
    std::vector<std::int32_t> out;
    out.reserve(count_);
    dense_.for_each([&](std::size_t i) { out.push_back(static_cast<std::int32_t>(i)); });
    return out;
  }

 private:
  void maybe_sparsify() {
    if (sparse_ || count_ > sparse_below_) return;
    sparse_ = true;
    ++epoch_;
    dense_.for_each([&](std::size_t i) {
      cells_.push_back(static_cast<std::int32_t>(i));
      mark_[i] = epoch_;
    });
    dense_ = Bitset();
  }

  const Engine& engine_;
  Bitset dense_, probe_;
  bool sparse_ = false;
  std::size_t count_ = 0, sparse_below_ = 0;
  std::vector<std::int32_t> cells_, next_;
  std::vector<std::uint32_t> mark_, probe_mark_;
  std::uint32_t epoch_ = 0, probe_epoch_ = 0;
};

// Breadth-first searches over the free cells with epoch-stamped arrays, so that a search
// costs only the cells it visits.
class LocalSearch {
 public:
  explicit LocalSearch(const World& world)
      : world_(world),
        stamp_(static_cast<std::size_t>(world.grid_size()), 0),
        value_(static_cast<std::size_t>(world.grid_size()), 0) {}

  // A close pair of occupied cells: searches from all of them at once, stopped where two
  // meet (their distance is at most twice the closest pair's, plus one).
  std::pair<std::int32_t, std::int32_t> close_pair(const std::vector<std::int32_t>& cells) {
    ++epoch_;
    queue_.assign(cells.begin(), cells.end());
    for (auto c : cells) {
      stamp_[static_cast<std::size_t>(c)] = epoch_;
      value_[static_cast<std::size_t>(c)] = c;  // the value is the search's origin
    }
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const auto c = queue_[head];
      for (auto d : world_.directions()) {
        const auto j = world_.neighbour(c, d);
        if (j == no_cell) continue;
        if (stamp_[static_cast<std::size_t>(j)] == epoch_) {
          const auto a = value_[static_cast<std::size_t>(c)], b = value_[static_cast<std::size_t>(j)];
          if (a != b) return {a, b};
          continue;
        }
        stamp_[static_cast<std::size_t>(j)] = epoch_;
        value_[static_cast<std::size_t>(j)] = value_[static_cast<std::size_t>(c)];
        queue_.push_back(j);
      }
    }
    return {no_cell, no_cell};
  }

  // A shortest path of commands taking a lone particle from a to b (discrete moves: the
  // free-space graph is symmetric, so the search runs from b until it meets a).
  Plan path(std::int32_t a, std::int32_t b) {
    ++epoch_;
    queue_.assign(1, b);
    stamp_[static_cast<std::size_t>(b)] = epoch_;
    value_[static_cast<std::size_t>(b)] = 0;
    for (std::size_t head = 0; head < queue_.size() && stamp_[static_cast<std::size_t>(a)] != epoch_; ++head) {
      const auto c = queue_[head];
      for (auto d : world_.directions()) {
        const auto j = world_.neighbour(c, d);
        if (j == no_cell || stamp_[static_cast<std::size_t>(j)] == epoch_) continue;
        stamp_[static_cast<std::size_t>(j)] = epoch_;
        value_[static_cast<std::size_t>(j)] = value_[static_cast<std::size_t>(c)] + 1;
        queue_.push_back(j);
      }
    }
    Plan p;
    if (stamp_[static_cast<std::size_t>(a)] != epoch_) return p;
    for (auto c = a; c != b;) {
      for (auto d : world_.directions()) {
        const auto j = world_.neighbour(c, d);
        if (j != no_cell && stamp_[static_cast<std::size_t>(j)] == epoch_ &&
            value_[static_cast<std::size_t>(j)] == value_[static_cast<std::size_t>(c)] - 1) {
          p.push_back(d);
          c = j;
          break;
        }
      }
    }
    return p;
  }

 private:
  const World& world_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::int32_t> value_, queue_;
  std::uint32_t epoch_ = 0;
};

}  // namespace

PlanResult scale_collect(const Engine& engine, const Bitset& start, const Limits& limits, const ScaleOptions& options) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  PlanResult result;
  result.algorithm = "scale";
  result.strategy = options.endgame_width ? "merge_beam" : "merge_collect_ab";
  // Every stop says why itself (collect's front door no longer infers it).
  const auto finish = [&](Status s, StopReason why, std::string_view note) {
    return finished(result, s, why, note, deadline.elapsed());
  };
  const auto time_reason = [&] { return deadline.stopped() ? StopReason::Stopped : StopReason::Time; };
  if (engine.model().large())
    return finish(Status::LimitReached, StopReason::DiedOut, "the scale planner is for small particles only");
  if (engine.model().maximal())
    return finish(Status::LimitReached, StopReason::DiedOut, "the scale planner handles discrete moves only");
  const std::size_t need = start.count();
  if (need <= 1) {
    result.has_plan = true;
    return finish(Status::Found, StopReason::None, "");
  }
  // Tables: marks, stamps, values (4 bytes per grid cell each), two bitsets, the component
  // ids, plus the lower bound's two distance arrays and its pair budget.
  const auto grid = static_cast<std::uint64_t>(world.grid_size());
  const ScaleBoundOptions bound_options;
  const std::uint64_t bytes = grid * 4 * 6 + grid / 4 + (options.lower_bound ? bound_options.pair_nodes * 40 : 0);
  result.peak_memory_mb = bytes >> 20;
  if (limits.max_memory_mb && bytes > (limits.max_memory_mb << 20))
    return finish(Status::LimitReached, StopReason::Memory, "memory limit below the planner's linear tables (" +
                                            std::to_string(bytes >> 20) + " MiB)");
  if (!in_one_component(world, free_components(world), start))
    return finish(Status::Infeasible, StopReason::None, "the particles lie in different components of the free space");

  // The bound first, so that every result carries it (a tenth of the time when limited).
  result.lower_bound = 1;
  std::string bound_note;
  if (options.lower_bound) {
    Limits rest = limits;
    if (limits.max_seconds > 0) rest.max_seconds = 0.1 * limits.max_seconds;
    const auto lb = scale_lower_bound(engine, start, rest, bound_options);
    result.lower_bound = std::max<std::uint64_t>(1, lb.value);
    bound_note = "; lower bound " + std::to_string(result.lower_bound) + " (gathering radius " +
                 std::to_string(lb.radius) + ", pair merge distance " + (lb.pair_exact ? "= " : ">= ") +
                 std::to_string(lb.pair_depth) + ")";
  }

  Swarm swarm(engine, start);
  LocalSearch search(world);
  std::size_t merge_steps = 0, pair_rounds = 0;
  const auto stop = [&]() -> std::optional<std::pair<StopReason, std::string>> {
    if (deadline.expired()) return std::pair{time_reason(), std::string("time limit reached")};
    if (limits.max_horizon && result.plan.size() > limits.max_horizon)
      return std::pair{StopReason::Horizon, std::string("plan length limit (max_horizon) reached")};
    if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
      return std::pair{StopReason::Nodes, std::string("node limit reached")};
    return std::nullopt;
  };
  const auto dirs = world.directions();
  Direction last = dirs.front();
  std::string phases;
  bool beam_tried = false;
  while (swarm.count() > 1) {
    if (auto why = stop()) return finish(Status::LimitReached, why->first, why->second);
    ++result.nodes_expanded;
    const auto m = swarm.merges();
    Direction best = last;
    for (auto d : dirs)
      if (m[static_cast<std::size_t>(d)] > m[static_cast<std::size_t>(best)]) best = d;
    if (m[static_cast<std::size_t>(best)] > 0) {
      swarm.apply(best);
      result.plan.push_back(best);
      last = best;
      ++merge_steps;
      continue;
    }
    if (options.endgame_width > 0 && !beam_tried) {
      // The first stall: the backward beam from the current configuration, within its share
      // of the time; when it stops without a plan the CollectAB steps below finish the job.
      beam_tried = true;
      Bitset now(static_cast<std::size_t>(world.grid_size()));
      for (auto c : swarm.cells()) now.set(static_cast<std::size_t>(c));
      BeamOptions bo;
      bo.width = options.endgame_width;
      bo.fast = true;
      Limits rest = limits;
      if (limits.max_seconds > 0)
        rest.max_seconds = std::max(0.001, options.endgame_share * (limits.max_seconds - deadline.elapsed()));
      if (limits.max_horizon)
        rest.max_horizon = limits.max_horizon > result.plan.size()
                               ? static_cast<std::uint32_t>(limits.max_horizon - result.plan.size())
                               : 1;
      const auto br = beam_collect(engine, now, rest, bo);
      result.peak_memory_mb = std::max(result.peak_memory_mb, br.peak_memory_mb);
      phases += "forward " + std::to_string(result.plan.size()) + " moves to " + std::to_string(swarm.count()) +
                " cells; ";
      if (br.has_plan) {
        phases += "backward beam " + std::to_string(br.plan.size()) + " moves";
        result.plan.insert(result.plan.end(), br.plan.begin(), br.plan.end());
        break;
      }
      phases += "backward beam stopped (" + br.note + "), CollectAB finishes; ";
      continue;
    }
    if (swarm.count() <= lookahead_cells && options.lookahead >= 2) {
      const Plan seq = swarm.best_sequence(options.lookahead);
      if (!seq.empty()) {
        for (auto d : seq) {
          swarm.apply(d);
          result.plan.push_back(d);
        }
        last = seq.back();
        ++merge_steps;
        continue;
      }
    }
    // No command merges: CollectAB on a close pair until any two particles merge.
    auto [a, b] = search.close_pair(swarm.cells());
    if (a == no_cell) throw std::logic_error("scale_collect: no two occupied cells share a component");
    const std::size_t before = swarm.count();
    while (swarm.count() == before) {
      if (auto why = stop()) return finish(Status::LimitReached, why->first, why->second);
      ++pair_rounds;
      ++result.nodes_expanded;
      const Plan p = search.path(a, b);
      if (p.empty()) throw std::logic_error("scale_collect: no path between two cells of one component");
      for (auto d : p) {
        swarm.apply(d);
        result.plan.push_back(d);
        a = engine.lone_move(a, d);
        b = engine.lone_move(b, d);
        last = d;
        if (swarm.count() < before) break;
        if (deadline.expired()) return finish(Status::LimitReached, time_reason(), "time limit reached");
      }
    }
  }
  result.has_plan = true;
  const std::size_t raw = result.plan.size();
  std::string note = phases + (phases.empty() ? "" : "; ") + std::to_string(merge_steps) + " merge steps, " +
                     std::to_string(pair_rounds) + " CollectAB rounds, " + std::to_string(raw) + " moves";
  bool limited = false;
  if (options.shorten) {
    Limits rest = limits;
    if (limits.max_seconds > 0)
      rest.max_seconds = std::max(0.001, options.shorten_share * (limits.max_seconds - deadline.elapsed()));
    ShortenOptions so;  // the fast heuristic's light settings (beam.cpp)
    so.window = 96;
    so.max_passes = 2;
    so.max_segment = 3;
    so.max_trial_work = std::size_t{1} << 16;
    ShortenReport report;
    result.plan = shorten_plan(engine, start, result.plan, rest, so, &report);
    note += "; post-optimisation " + std::to_string(raw) + " -> " + std::to_string(result.plan.size());
    if (report.stopped_by_limit) {
      note += " (stopped by the time limit)";
      limited = true;
    }
  }
  note += bound_note;
  return finish(limited ? Status::LimitReached : Status::Found, limited ? time_reason() : StopReason::None, note);
}

}  // namespace tilt::plan
