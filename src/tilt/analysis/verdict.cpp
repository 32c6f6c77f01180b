// The verdict logic (docs/theory.md gives each criterion and why it is sound). Order:
//   all models   already collected?  particles in different components (or, sticky, in a
//                component without a target)?
//   small        particles in two different closed classes (trapped)?  pair graph:
//                an unmergeable initial pair (necessary condition fails)?  every pair
//                reachable from the initial pairs mergeable (sufficient condition holds)?
//   all models   exact BFS over reachable configurations with the fast engine, within the
//                limits: found / exhausted / unknown. Small particles prune configurations
//                that hold an unmergeable pair (such a pair never merges).
#include "tilt/analysis/verdict.hpp"

#include <algorithm>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/analysis/transition_graph.hpp"
#include "tilt/core/cell_text.hpp"
#include "tilt/core/components.hpp"
#include "tilt/core/config_bfs.hpp"
#include "tilt/core/engine.hpp"

namespace tilt::analysis {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::Collectable: return "collectable";
    case Verdict::NotCollectable: return "not_collectable";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

std::string_view to_string(Reason r) {
  switch (r) {
    case Reason::AlreadyCollected: return "already_collected";
    case Reason::Disconnected: return "disconnected";
    case Reason::NoTarget: return "no_target";
    case Reason::Trapped: return "trapped";
    case Reason::UnmergeablePair: return "unmergeable_pair";
    case Reason::AllPairsMergeable: return "all_pairs_mergeable";
    case Reason::DiscreteConnected: return "discrete_connected";
    case Reason::StickyDelivery: return "sticky_delivery";
    case Reason::Found: return "found";
    case Reason::Exhausted: return "exhausted";
    case Reason::LimitReached: return "limit_reached";
  }
  return "limit_reached";
}

std::string_view source(Reason r) {
  switch (r) {
    case Reason::AlreadyCollected: return "the initial configuration";
    case Reason::Disconnected: return "paper Fig. 3a (free-space components)";
    case Reason::NoTarget: return "free-space components (sticky target)";
    case Reason::Trapped: return "paper Fig. 3b (closed classes of the single-particle graph)";
    case Reason::UnmergeablePair: return "pair graph: necessary condition (docs/theory.md step 3)";
    case Reason::AllPairsMergeable: return "pair graph: sufficient condition (docs/theory.md step 4)";
    case Reason::DiscreteConnected: return "paper Theorem 1 (CollectAB collects any connected swarm)";
    case Reason::StickyDelivery: return "paper Theorem 4 (nearest particle first, at most m*D commands)";
    case Reason::Found: return "exact search (a validated plan)";
    case Reason::Exhausted: return "exact search (the reachable configurations)";
    case Reason::LimitReached: return "a limit";
  }
  return "a limit";
}

namespace {

std::vector<std::int32_t> component_cells(const World& w, const Components& comp, std::int32_t id) {
  std::vector<std::int32_t> out;
  for (std::size_t k = 0; k < comp.dense_component.size(); ++k)
    if (comp.dense_component[k] == id) out.push_back(w.free_cells()[k]);
  return out;
}

enum class SearchOutcome { Found, Exhausted, Limit };

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::Limit;
  Plan plan;
  std::uint64_t stored = 0;
};

// Breadth-first search over configurations reachable from `start` (shortest plan when
// found); a configuration counts as the goal when it is reached, before it is stored.
// `dead(config)` prunes configurations that can never be collected.
template <class Dead>
SearchResult search(const Engine& engine, const Bitset& start, const Limits& limits, const Deadline& deadline,
                    Dead&& dead) {
  SearchResult r;
  r.stored = 1;
  if (engine.collected(start)) {
    r.outcome = SearchOutcome::Found;
    return r;
  }
  const std::uint64_t memory_limit = limits.max_memory_mb << 20;
  try {
    ConfigBfs bfs(engine, start);
    while (!bfs.exhausted()) {
      bfs.take();
      if ((bfs.current_id() & 255) == 0 && deadline.expired()) return r;
      for (auto d : engine.world().directions()) {
        const Bitset& next = bfs.move(d);
        if (bfs.known()) continue;
        if (engine.collected(next)) {
          r.outcome = SearchOutcome::Found;
          r.plan = bfs.path(bfs.current_id());
          r.plan.push_back(d);
          return r;
        }
        if (dead(next)) continue;
        if (limits.max_nodes && bfs.size() >= limits.max_nodes) return r;
        if (memory_limit && bfs.store().memory_bytes() + bfs.store().next_growth_bytes() > memory_limit) return r;
        if (bfs.size() >= ConfigStore::max_nodes()) return r;
        bfs.keep();
        r.stored = bfs.size();
      }
    }
  } catch (const std::bad_alloc&) {
    return r;
  }
  r.outcome = SearchOutcome::Exhausted;
  return r;
}

void apply_search(Analysis& a, const SearchResult& s, const Model& model) {
  a.facts.configurations = s.stored;
  switch (s.outcome) {
    case SearchOutcome::Found:
      a.verdict = Verdict::Collectable;
      a.reason = Reason::Found;
      a.plan = s.plan;
      a.explanation = "an exact search over reachable configurations found a collecting plan of " +
                      std::to_string(s.plan.size()) + " commands";
      break;
    case SearchOutcome::Exhausted:
      a.verdict = Verdict::NotCollectable;
      a.reason = Reason::Exhausted;
      a.explanation = "all " + std::to_string(s.stored) + " reachable configurations" +
                      (model.large() ? "" : " that could still be collected") +
                      " were explored and none is collected";
      break;
    case SearchOutcome::Limit:
      a.verdict = Verdict::Unknown;
      a.reason = Reason::LimitReached;
      a.explanation = "a limit stopped the configuration search after " + std::to_string(s.stored) +
                      " configurations";
      break;
  }
}

inline std::uint64_t tri(std::uint32_t i, std::uint32_t j) {
  if (i > j) std::swap(i, j);
  const std::uint64_t jj = j;
  return jj * (jj - 1) / 2 + i;
}

}  // namespace

Analysis analyze(const World& world, const Model& model_in, const Limits& limits, const AnalyzeOptions& options) {
  const Deadline deadline(limits.max_seconds);
  Analysis a;
  // The engine (masks, stop tables, segments: several passes over the grid) is built only
  // for the criteria that simulate; small particles start on the world's particles.
  Model model = model_in;
  if (!model.large() || world.targets().empty()) model.sticky = false;  // as the Engine resolves it
  std::optional<Engine> engine_store;
  const auto engine = [&]() -> const Engine& {
    if (!engine_store) engine_store.emplace(world, model);
    return *engine_store;
  };
  const Bitset start = model.large() ? engine().start() : world.initial();
  std::vector<std::int32_t> particles;
  start.for_each([&](std::size_t i) { particles.push_back(static_cast<std::int32_t>(i)); });
  a.facts.free_cells = world.free_count();
  a.facts.particles = static_cast<std::int32_t>(particles.size());
  auto finish = [&]() -> Analysis& {
    a.facts.seconds = deadline.elapsed();
    return a;
  };

  // Free-space components (Fig. 3a).
  const Components comp = free_components(world);
  a.facts.components = comp.count();
  {
    std::vector<bool> holds(static_cast<std::size_t>(comp.count()), false);
    for (auto p : particles) holds[static_cast<std::size_t>(comp.of(world, p))] = true;
    a.facts.particle_components = static_cast<std::int32_t>(std::count(holds.begin(), holds.end(), true));
  }
  // The pair graph (small particles): built once; its counts are reported as facts even
  // when a cheaper criterion decides first.
  std::optional<PairGraph> g;
  bool pair_graph_tried = false;
  // `needed`: the verdict depends on the table; otherwise it is built only for small worlds.
  auto pair_facts = [&](bool needed) {
    if (model.large() || pair_graph_tried) return;
    if (!needed && world.free_count() > pair_facts_max_cells) return;
    pair_graph_tried = true;
    a.facts.pair_graph_bytes_needed = PairGraph::table_bytes(world.free_count());
    Limits pg_limits = limits;
    if (limits.max_seconds > 0) pg_limits.max_seconds = std::max(0.001, limits.max_seconds - deadline.elapsed());
    g = build_pair_graph(world, model.move, pg_limits);
    if (!g) return;
    a.facts.pair_graph_built = true;
    a.facts.pairs = g->pairs();
    a.facts.mergeable_pairs = g->mergeable_pairs();
    a.facts.unmergeable_pairs = g->unmergeable_pairs();
    a.facts.max_merge_distance = g->max_distance();
    // World-level fact: every configuration in the first particle's component is
    // collectable iff every pair of cells in it is mergeable.
    const auto pc = comp.of(world, particles.front());
    bool all = true;
    const auto n = static_cast<std::uint32_t>(world.free_count());
    for (std::uint32_t j = 1; j < n && all; ++j) {
      if (comp.dense_component[j] != pc) continue;
      for (std::uint32_t i = 0; i < j; ++i)
        if (comp.dense_component[i] == pc &&
            g->distance_dense(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)) < 0) {
          all = false;
          break;
        }
    }
    a.facts.every_configuration_collectable = all;
  };

  if (model.large() ? engine().collected(start) : particles.size() <= 1) {
    a.verdict = Verdict::Collectable;
    a.reason = Reason::AlreadyCollected;
    a.plan = Plan{};
    a.explanation = model.sticky ? "every particle starts on a target cell and is delivered at once"
                                 : "the particles are already collected";
    return finish();
  }
  if (model.sticky) {
    std::vector<bool> has_target(static_cast<std::size_t>(comp.count()), false);
    for (auto t : world.targets()) has_target[static_cast<std::size_t>(comp.of(world, t))] = true;
    for (auto p : particles)
      if (!has_target[static_cast<std::size_t>(comp.of(world, p))]) {
        a.verdict = Verdict::NotCollectable;
        a.reason = Reason::NoTarget;
        a.witness_cells = {p};
        a.witness_regions = {component_cells(world, comp, comp.of(world, p))};
        a.explanation = "the particle at " + cell_text(world, p) +
                        " lies in a free-space component without a target cell, so it can never be delivered";
        return finish();
      }
  } else {
    for (auto p : particles)
      if (comp.of(world, p) != comp.of(world, particles.front())) {
        const auto q = particles.front();
        a.verdict = Verdict::NotCollectable;
        a.reason = Reason::Disconnected;
        a.witness_cells = {q, p};
        a.witness_regions = {component_cells(world, comp, comp.of(world, q)),
                             component_cells(world, comp, comp.of(world, p))};
        a.explanation = "the particles at " + cell_text(world, q) + " and " + cell_text(world, p) +
                        " lie in different components of the free space (" +
                        std::to_string(comp.count()) + " components), so they can never meet";
        pair_facts(false);
        return finish();
      }
  }

  if (options.theory_first && !model.maximal()) {
    // The particles share a component (checked above), so the paper's theorems decide.
    if (model.sticky) {
      // Theorem 4 (sticky_target.hpp): the particle nearest to a target is never blocked on
      // its shortest path, so delivering the nearest one each time delivers all.
      a.verdict = Verdict::Collectable;
      a.reason = Reason::StickyDelivery;
      a.explanation = "every particle's free-space component holds a target cell, so delivering the particle "
                      "nearest to a target along a shortest path, again and again, delivers all " +
                      std::to_string(particles.size()) + " (paper Theorem 4, at most m*D commands)";
      return finish();
    }
    if (!model.large()) {
      // Theorem 1: CollectAB(a, b) merges any two particles of one bounded component, so
      // the swarm is collected after at most m - 1 merges (docs/theory.md).
      a.verdict = Verdict::Collectable;
      a.reason = Reason::DiscreteConnected;
      a.facts.sccs = comp.count();  // discrete moves: every component is one closed class
      a.facts.closed_classes = comp.count();
      a.facts.occupied_closed_classes = 1;
      a.explanation = "all " + std::to_string(particles.size()) +
                      " particles lie in one component of a bounded world and moves are discrete, so "
                      "CollectAB merges any two of them and m - 1 merges collect the swarm (paper Theorem 1)";
      pair_facts(false);  // small worlds only; the tests check that it agrees
      if (!a.facts.every_configuration_collectable) a.facts.every_configuration_collectable = true;
      return finish();
    }
  }

  if (model.large()) {
    // Exhaustive search over occupancy bitsets (particles are indistinguishable, so the
    // bitset is the canonical configuration); nothing is pruned.
    apply_search(a, search(engine(), start, limits, deadline, [](const Bitset&) { return false; }), model);
    return finish();
  }

  // Small particles: closed classes of the single-particle graph (Fig. 3b).
  const TransitionClasses tc = transition_classes(world, model.move);
  a.facts.sccs = tc.scc_count;
  a.facts.closed_classes = static_cast<std::int32_t>(tc.closed_classes.size());
  {
    std::vector<std::int32_t> first_in(tc.closed_classes.size(), no_cell);
    std::int32_t occupied = 0;
    for (auto p : particles) {
      const auto c = tc.closed_class_of(world, p);
      if (c >= 0 && first_in[static_cast<std::size_t>(c)] == no_cell) {
        first_in[static_cast<std::size_t>(c)] = p;
        ++occupied;
      }
    }
    a.facts.occupied_closed_classes = occupied;
    if (occupied >= 2) {
      std::vector<std::size_t> which;
      for (std::size_t c = 0; c < first_in.size(); ++c)
        if (first_in[c] != no_cell) which.push_back(c);
      const auto p = first_in[which[0]], q = first_in[which[1]];
      a.verdict = Verdict::NotCollectable;
      a.reason = Reason::Trapped;
      a.witness_cells = {p, q};
      for (auto c : which) a.witness_regions.push_back(tc.closed_classes[c]);
      a.explanation = "the particles at " + cell_text(world, p) + " and " + cell_text(world, q) +
                      " are trapped in different closed regions that no " + std::string(to_string(model.move)) +
                      " move leaves (" + std::to_string(occupied) + " occupied traps), so they can never meet";
      pair_facts(false);
      return finish();
    }
  }

  pair_facts(true);
  if (!g) {
    a.verdict = Verdict::Unknown;
    a.reason = Reason::LimitReached;
    const bool memory = limits.max_memory_mb && *a.facts.pair_graph_bytes_needed > (limits.max_memory_mb << 20);
    a.explanation = memory ? "the pair graph needs " + std::to_string(*a.facts.pair_graph_bytes_needed >> 20) +
                                 " MiB, over the memory limit of " + std::to_string(limits.max_memory_mb) +
                                 " MiB; the components and closed classes do not decide this world"
                           : "a limit stopped the pair-graph analysis; the components and closed classes do not "
                             "decide this world";
    return finish();
  }
  const auto pc = comp.of(world, particles.front());

  // Necessary: every pair of initial particles mergeable.
  std::int32_t lower = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (std::size_t j = i + 1; j < particles.size(); ++j) {
      const auto d = g->distance(particles[i], particles[j]);
      if (d < 0) {
        a.facts.initial_pairs_mergeable = false;
        a.verdict = Verdict::NotCollectable;
        a.reason = Reason::UnmergeablePair;
        a.witness_cells = {particles[i], particles[j]};
        a.explanation = "the particles at " + cell_text(world, particles[i]) + " and " +
                        cell_text(world, particles[j]) + " can never be merged: no command sequence brings them "
                        "into one cell (pair graph)";
        return finish();
      }
      lower = std::max(lower, d);
    }
  a.facts.initial_pairs_mergeable = true;
  a.facts.merge_lower_bound = lower;

  // Sufficient: every pair reachable from the initial pairs is mergeable (then merging any
  // two particles, again and again, collects the swarm).
  {
    const auto n = static_cast<std::uint32_t>(world.free_count());
    std::int32_t in_comp = 0;
    for (auto c : comp.dense_component) in_comp += c == pc;
    bool ok = true;
    std::optional<std::pair<std::int32_t, std::int32_t>> bad;
    std::uint64_t reached = 0;
    if (static_cast<std::int32_t>(particles.size()) == in_comp) {
      // The particles fill their component: every pair of it is an initial pair.
      ok = *a.facts.every_configuration_collectable;
      reached = std::uint64_t(in_comp) * (in_comp - 1) / 2;
    } else {
      std::vector<std::vector<std::uint32_t>> img;
      for (auto d : world.directions()) {
        std::vector<std::uint32_t> t(n);
        for (std::uint32_t k = 0; k < n; ++k)
          t[k] = static_cast<std::uint32_t>(world.dense(lone_move(world, model.move, world.free_cells()[k], d)));
        img.push_back(std::move(t));
      }
      std::vector<std::uint64_t> seen((g->pairs() + 63) / 64, 0);
      std::vector<std::pair<std::uint32_t, std::uint32_t>> queue;
      auto push = [&](std::uint32_t i, std::uint32_t j) {
        if (i == j) return;
        const auto k = tri(i, j);
        if (seen[k >> 6] >> (k & 63) & 1) return;
        seen[k >> 6] |= std::uint64_t{1} << (k & 63);
        queue.emplace_back(i, j);
      };
      for (std::size_t i = 0; i < particles.size(); ++i)
        for (std::size_t j = i + 1; j < particles.size(); ++j)
          push(static_cast<std::uint32_t>(world.dense(particles[i])), static_cast<std::uint32_t>(world.dense(particles[j])));
      for (std::size_t h = 0; h < queue.size() && ok; ++h) {
        const auto [i, j] = queue[h];
        if (g->distance_dense(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)) < 0) {
          ok = false;
          bad = std::pair{world.free_cells()[i], world.free_cells()[j]};
          break;
        }
        for (const auto& t : img) push(t[i], t[j]);
        if ((h & 0xFFFF) == 0 && deadline.expired()) break;
      }
      reached = queue.size();
      if (ok && deadline.expired()) {
        a.verdict = Verdict::Unknown;
        a.reason = Reason::LimitReached;
        a.explanation = "the time limit stopped the search over pairs reachable from the particles";
        return finish();
      }
    }
    a.facts.reachable_pairs_mergeable = ok;
    if (ok) a.facts.reachable_pairs = reached;
    if (ok) {
      a.verdict = Verdict::Collectable;
      a.reason = Reason::AllPairsMergeable;
      a.explanation = "every pair of particle positions reachable from the initial particles (" +
                      std::to_string(reached) + " pairs) is mergeable, so merging two particles at a time "
                      "collects the swarm in at most " + std::to_string(particles.size() - 1) + " merges";
      return finish();
    }
    (void)bad;
  }

  // Between the conditions: exact search, pruning configurations with an unmergeable pair.
  auto dead = [&](const Bitset& c) {
    std::vector<std::int32_t> cells;
    c.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
    for (std::size_t i = 0; i < cells.size(); ++i)
      for (std::size_t j = i + 1; j < cells.size(); ++j)
        if (g->distance(cells[i], cells[j]) < 0) return true;
    return false;
  };
  apply_search(a, search(engine(), start, limits, deadline, dead), model);
  if (a.verdict == Verdict::Unknown)
    a.explanation += "; every pair of initial particles is mergeable but some reachable pair is not, so the "
                     "pairwise conditions do not decide";
  return finish();
}

}  // namespace tilt::analysis
