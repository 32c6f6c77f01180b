#include "tilt/plan/anytime.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/merge_words.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace tilt::plan {
namespace {

// Share of the budget the pair graph may take (it is skipped when it does not fit).
constexpr double pair_graph_share = 0.15;
// The pair graph's memory when the caller sets no limit.
constexpr std::uint64_t pair_graph_memory_mb = 1024;
// Share of the budget the exact solver gets on the whole start (small worlds).
constexpr double exact_share = 0.5;
// The exact solver's quadruple table on the whole start only up to this many free cells
// (C(150, 4) entries: about 200 MB while it is built).
constexpr std::int32_t exact_quadruple_cells = 150;
// The exact solver's memory when the caller sets no limit.
constexpr std::uint64_t exact_memory_mb = 1024;
// Time cap of one exact suffix re-plan.
constexpr double exact_suffix_seconds = 2.0;
// Plans kept for splicing.
constexpr std::size_t pool_size = 6;
// Restarts from the configurations after 1..restart_prefixes letters of the best plan.
constexpr std::size_t restart_prefixes = 7;
// Meeting beams grow this much wider each round.
constexpr std::size_t meeting_width_step = 37;
// After this many meeting rounds in a row without a shorter plan the widths double.
constexpr std::size_t meeting_idle_rounds = 8;
// The widest beam tried: its buffers (about 5 x width x grid words x 8 bytes) stay under this.
constexpr double max_beam_bytes = 256.0 * (1 << 20);

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

}  // namespace

PlanResult thorough_collect(const Engine& engine, const Bitset& start, const Limits& limits,
                            const ThoroughOptions& options) {
  const Deadline clock(0);
  const World& world = engine.world();
  const double budget = limits.max_seconds > 0    ? limits.max_seconds
                        : options.budget_seconds > 0 ? options.budget_seconds
                                                     : thorough_default_seconds;
  const auto stop_requested = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };
  const auto left = [&] { return budget - clock.elapsed(); };
  const auto halted = [&] { return stop_requested() || left() <= 0; };
  // The caller's limits with at most `cap` seconds (and never past the budget).
  const auto within = [&](double cap) {
    Limits l = limits;
    l.max_seconds = std::max(0.001, std::min(cap, left()));
    return l;
  };
  // The exact solver's node store grows with its time: capped unless the caller capped it.
  const auto exact_limits = [&](double cap) {
    Limits l = within(cap);
    if (!l.max_memory_mb) l.max_memory_mb = exact_memory_mb;
    return l;
  };

  PlanResult result;
  result.algorithm = "thorough";
  result.strategy = "anytime";
  const auto show = [&](const std::string& what) {
    if (!options.progress) return;
    ProgressState st;
    st.nodes = result.nodes_expanded;
    st.depth = result.plan.size();
    st.lower = result.lower_bound;
    if (result.has_plan) st.upper = result.plan.size();
    st.note = what;
    options.progress->update(st);
  };
  // Every stop says why itself (collect's front door no longer infers it).
  const auto finish = [&](Status s, StopReason why = StopReason::None) {
    show("done");
    if (options.progress) options.progress->finish();
    return finished(result, s, why, "", clock.elapsed());
  };
  const auto say = [&](const std::string& n) { result.note += (result.note.empty() ? "" : "; ") + n; };
  if (engine.model().large()) {
    say("the thorough planner is for small particles only");
    return finish(Status::LimitReached, StopReason::DiedOut);
  }
  const auto collects = [&](const Bitset& from, const Plan& p) {
    Bitset c = from;
    engine.apply(c, p);
    return c.count() == 1 && (!options.cell || c.test(static_cast<std::size_t>(*options.cell)));
  };

  // 1. The fast heuristic, exactly as `collect --algorithm greedy` runs it.
  {
    BeamOptions bo;
    bo.width = greedy_width(world);
    bo.fast = true;
    bo.cell = options.cell;
    bo.stop = options.stop;
    auto g = beam_collect_shortened(engine, start, limits, bo);
    result.nodes_expanded += g.nodes_expanded;
    result.peak_memory_mb = std::max(result.peak_memory_mb, g.peak_memory_mb);
    result.lower_bound = g.lower_bound;
    if (g.has_plan) {
      result.plan = std::move(g.plan);
      result.has_plan = true;
      say("greedy " + std::to_string(result.plan.size()) + " in " + seconds_text(clock.elapsed()) + " s");
      if (options.on_improve) options.on_improve(clock.elapsed(), result.plan.size());
    } else {
      say("greedy: " + g.note);
    }
  }
  const auto proven = [&] { return result.has_plan && result.plan.size() <= result.lower_bound; };

  // 2. The pair graph on worlds where it is cheap enough: the lower bound, two-cell tails,
  // and Eppstein's greedy (which decides collectability) when the backward beam failed.
  std::optional<analysis::PairGraph> pairs;
  if (!halted() && (world.free_count() <= thorough_pair_cells || (!result.has_plan && !options.cell))) {
    show("pair graph");
    Limits pl = within(result.has_plan ? pair_graph_share * budget : left());
    if (!pl.max_memory_mb) pl.max_memory_mb = pair_graph_memory_mb;  // 100,000-cell maps would need 10 GiB
    pairs = analysis::build_pair_graph(world, engine.model().move, pl);
    if (pairs) {
      const auto lb = max_merge_distance(*pairs, dense_cells(world, start));
      if (lb < 0) {
        say("two occupied cells can never be merged");
        result.plan.clear();
        result.has_plan = false;
        return finish(Status::Infeasible);
      }
      result.lower_bound = std::max<std::uint64_t>(result.lower_bound, static_cast<std::uint64_t>(lb));
      if (!result.has_plan && !options.cell) {
        GreedyOptions go;
        go.rule = GreedyRule::Eppstein;
        auto g = greedy_collect(engine, start, *pairs, within(left()), go);
        if (g.status == Status::Infeasible) {
          say(g.note);
          return finish(Status::Infeasible);
        }
        if (g.has_plan) {
          result.plan = std::move(g.plan);
          result.has_plan = true;
          say("Eppstein's greedy " + std::to_string(result.plan.size()) + " (the backward beam found none)");
          if (options.on_improve) options.on_improve(clock.elapsed(), result.plan.size());
        }
      }
    }
  }
  if (!result.has_plan) {
    say(stop_requested() ? "stopped on request" : "no plan found");
    return finish(Status::LimitReached, stop_requested() || clock.stopped() ? StopReason::Stopped
                                        : left() <= 0 || clock.expired()  ? StopReason::Time
                                                                          : StopReason::DiedOut);
  }

  ShortenOptions so;
  if (pairs) so.pairs = &*pairs;
  so.stop = options.stop;
  std::size_t improvements = 0;
  // Takes a new plan (from `start`, or after the first `prefix` letters of the best plan,
  // from the configuration `from` there): kept when shorter.
  const auto offer = [&](Plan suffix, std::size_t prefix, const Bitset& from, const std::string& move) {
    if (!collects(from, suffix) || prefix + suffix.size() >= result.plan.size()) return false;
    Plan p(result.plan.begin(), result.plan.begin() + static_cast<std::ptrdiff_t>(prefix));
    p.insert(p.end(), suffix.begin(), suffix.end());
    if (!collects(start, p)) return false;  // cannot happen: motion is deterministic
    result.plan = std::move(p);
    ++improvements;
    say(move + " " + std::to_string(result.plan.size()) + " at " + seconds_text(clock.elapsed()) + " s");
    if (options.on_improve) options.on_improve(clock.elapsed(), result.plan.size());
    show(move);
    return true;
  };
  // The plans found so far (shortest first): a new plan is spliced with each of them.
  std::vector<Plan> pool;
  const auto polish = [&](Plan p) {
    if (!options.shorten) return p;
    // Splices of the plan with itself (the longest provable segment deletions), then with the pool.
    for (Plan q = splice_plans(engine, start, p, p, within(left()), options.stop); q.size() < p.size();
         q = splice_plans(engine, start, p, p, within(left()), options.stop))
      p = std::move(q);
    for (const auto& other : pool) {
      if (halted()) break;
      auto q = splice_plans(engine, start, p, other, within(left()), options.stop);
      if (q.size() < p.size()) p = std::move(q);
      q = splice_plans(engine, start, other, p, within(left()), options.stop);
      if (q.size() < p.size()) p = std::move(q);
    }
    // The windowed post-optimisation only for plans that may come near the best (it costs
    // about as much as a narrow beam on the leaf).
    if (!halted() && static_cast<double>(p.size()) < 1.03 * static_cast<double>(result.plan.size()) + 1)
      p = shorten_plan(engine, start, p, within(left()), so);
    return p;
  };
  const auto found = [&](Plan p, const std::string& move) {
    p = polish(std::move(p));
    offer(p, 0, start, move);
    if (std::find(pool.begin(), pool.end(), p) == pool.end()) {
      pool.push_back(std::move(p));
      std::sort(pool.begin(), pool.end(), [](const Plan& x, const Plan& y) { return x.size() < y.size(); });
      if (pool.size() > pool_size) pool.pop_back();
    }
  };

  // 3. Small worlds: the exact solver on the whole start, with the best plan as incumbent.
  const bool small_world = world.free_count() <= thorough_exact_cells;
  if (options.exact && small_world && !halted() && !proven()) {
    show("exact search");
    ExactOptions eo;
    eo.incumbent = result.plan;
    eo.cell = options.cell;
    eo.threads = 1;
    eo.greedy_incumbent = false;  // the best plan is the incumbent
    eo.quadruples = world.free_count() <= exact_quadruple_cells;
    auto e = exact_search(engine, start, exact_limits(exact_share * budget), eo);
    result.nodes_expanded += e.nodes_expanded;
    result.lower_bound = std::max(result.lower_bound, e.lower_bound);
    if (e.has_plan) offer(e.plan, 0, start, "exact search");
    if (e.optimal && e.has_plan) {
      result.optimal = true;
      say("optimal (exact search)");
      return finish(Status::Found);
    }
  }
  found(result.plan, "splices and post-optimisation");

  // 4. Small worlds: exact re-planning of the suffixes after the first moments the swarm is
  // down to n/2, n/4, ... occupied cells, the longest suffix first that fits.
  if (options.exact && small_world) {
    std::vector<std::size_t> cuts;  // positions in the best plan, increasing
    Bitset c = start;
    std::size_t want = start.count() / 2;
    for (std::size_t i = 0; i < result.plan.size() && want >= 2; ++i) {
      engine.apply(c, result.plan[i]);
      if (c.count() <= want) {
        cuts.push_back(i + 1);
        while (want >= 2 && c.count() <= want) want /= 2;
      }
    }
    for (auto k : cuts) {
      if (halted() || proven() || k >= result.plan.size()) break;
      Bitset from = start;
      engine.apply(from, Plan(result.plan.begin(), result.plan.begin() + static_cast<std::ptrdiff_t>(k)));
      ExactOptions eo;
      eo.incumbent = Plan(result.plan.begin() + static_cast<std::ptrdiff_t>(k), result.plan.end());
      eo.cell = options.cell;
      eo.threads = 1;
      eo.greedy_incumbent = false;
      eo.quadruples = false;  // its table takes longer to build than a suffix gets
      const std::string at = " from step " + std::to_string(k) + " (" + std::to_string(from.count()) + " cells)";
      show("exact suffix" + at);
      const auto e = exact_search(engine, from, exact_limits(exact_suffix_seconds), eo);
      result.nodes_expanded += e.nodes_expanded;
      if (e.has_plan && offer(e.plan, k, from, "exact suffix" + at)) break;  // the later cuts moved
    }
  }

  // 5. The backward beam from the whole start at the thorough width (the former `beam`),
  // then rounds of restarts from the configurations after the first 1..restart_prefixes
  // letters of the best plan (a few letters change which basins the beam grows: on the
  // leaf its plans vary by +-8 % between such starts), the first round at a third of the
  // thorough width; every beam meets the best plan (see the width rule at the loop's end).
  const auto words = static_cast<double>((world.grid_size() + 63) / 64);
  const std::size_t base = options.width ? options.width : thorough_beam_width;
  const auto fits = [&](std::size_t w) { return 5.0 * static_cast<double>(w) * words * 8.0 <= max_beam_bytes; };
  // The last beam's time / (width x depth), plain [0] and with the look-ahead [1]: for estimates.
  double seconds_per_width_depth[2] = {0, 0};
  const auto affordable = [&](std::size_t w, bool look) {
    const double rate = seconds_per_width_depth[look] > 0 ? seconds_per_width_depth[look] : seconds_per_width_depth[0];
    return rate == 0 || rate * static_cast<double>(w) * static_cast<double>(result.plan.size()) < left();
  };
  std::size_t width = options.lookahead_first ? std::max<std::size_t>(1, base / 3) : base;
  bool out_of_time = false;  // no restart fits into the time left
  const bool meet = options.meet && !options.cell;
  std::size_t round = 0, idle_rounds = 0;
  for (bool first = true; options.restarts && !halted() && !proven() && fits(width); first = false, ++round) {
    bool ran = false;
    const std::size_t length_before = result.plan.size();
    // With the meeting a restart from the whole start differs from the first beam (its
    // width does). First in the round: on the leaf 687 in 60 s, last 716 (arena and
    // den312d did better with it last: 107 and 260 against 114 and 264; the course is chaotic).
    for (std::size_t k = first || meet ? 0 : 1; k <= (first ? 0 : restart_prefixes); ++k) {
      if (halted() || proven() || k >= result.plan.size()) break;
      // Which restarts rank with the look-ahead (ThoroughOptions::lookahead_*; none by default).
      const bool look = first ? options.lookahead_first
                        : options.lookahead_idle && idle_rounds >= meeting_idle_rounds
                            ? true
                            : options.lookahead_every && (round + k) % options.lookahead_every == 1 % options.lookahead_every;
      const bool prune = meet && options.lookahead_prune && !first;  // (λ 0: the plain ranking)
      const bool costly = look || prune;  // its time estimate apart
      if (!affordable(width, costly)) continue;
      const Plan prefix(result.plan.begin(), result.plan.begin() + static_cast<std::ptrdiff_t>(k));
      Bitset from = start;
      engine.apply(from, prefix);
      const Plan rest(result.plan.begin() + static_cast<std::ptrdiff_t>(k), result.plan.end());
      BeamOptions bo;
      bo.width = width;
      bo.cell = options.cell;
      bo.stop = options.stop;
      // The look-ahead: to rank (look) or only to prune the meeting beams.
      if (costly) {
        bo.lookahead_pool = 2 * width;
        bo.lookahead_samples = options.lookahead_samples;
        bo.lookahead_levels = 32;
        bo.lookahead_lambda = !look ? 0.0 : options.lookahead_samples ? thorough_lookahead_lambda : 1.0;
        bo.lookahead_missing = std::max<std::size_t>(
            1, static_cast<std::size_t>(thorough_lookahead_outside * static_cast<double>(from.count())));
        bo.lookahead_prune = prune;
      }
      // A look-ahead ranking may wander (no plan within 4 n + 64 depths): a plan twice the best is no use.
      if (look) bo.max_depth = 2 * result.plan.size() + 64;
      Plan own;  // the beam's own plan: a longer one may still post-optimise below the best
      std::vector<Plan> others;  // the pool's other plans, met too by a beam from the start
      if (meet) {
        bo.incumbent = &rest;
        bo.own_plan = &own;
        if (k == 0 && options.meet_pool) {
          for (const auto& q : pool)
            if (q != result.plan) others.push_back(q);
          bo.more_incumbents = &others;
        }
      }
      const std::string move = std::string(meet ? "meeting beam" : "beam") + (look ? " (look-ahead)" : "") +
                               " width " + std::to_string(width) +
                               " after " + std::to_string(k) + " letters";
      show(move);
      const Deadline t(0);
      auto r = beam_collect(engine, from, within(left()), bo);
      ran = true;
      result.nodes_expanded += r.nodes_expanded;
      result.peak_memory_mb = std::max(result.peak_memory_mb, r.peak_memory_mb);
      const std::size_t depth = std::max(own.size(), r.has_plan ? r.plan.size() : 0);
      if (depth > 0)
        seconds_per_width_depth[costly] = t.elapsed() / (static_cast<double>(width) * static_cast<double>(depth));
      if (r.has_plan) {
        Plan p = prefix;
        p.insert(p.end(), r.plan.begin(), r.plan.end());
        found(std::move(p), move);
      }
      if (!own.empty() && (!r.has_plan || own != r.plan)) {
        Plan p = prefix;
        p.insert(p.end(), own.begin(), own.end());
        found(std::move(p), move + " (its own plan)");
      }
    }
    if (!ran && seconds_per_width_depth[0] > 0 && !affordable(width, false)) {  // nothing wider fits either
      out_of_time = true;
      break;
    }
    idle_rounds = meet && result.plan.size() == length_before ? idle_rounds + 1 : 0;
    // Meeting beams: about a third of the thorough width, a little wider each round (the
    // beam's course changes with its width) until meeting_idle_rounds rounds in a row found
    // nothing shorter, then twice as wide each round, as the plain restarts always are.
    width = first                                    ? std::max<std::size_t>(1, base / 3)
            : meet && (idle_rounds < meeting_idle_rounds || options.lookahead_idle)
                ? std::max<std::size_t>(1, base / 3) + meeting_width_step * round
                                                        : 2 * width;
  }
  if (proven()) {
    result.optimal = true;
    say("optimal (meets the lower bound)");
  }
  say(std::to_string(improvements) + " improvements; " +
      (stop_requested()           ? "stopped on request"
       : halted() || out_of_time ? "time budget used"
                                 : "nothing more to try"));
  return finish(Status::Found);
}

}  // namespace tilt::plan
