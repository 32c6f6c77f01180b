// The bound checkers (bound_checkers.hpp). One CollectAB run feeds the four Theorem 1-3
// checkers, one sticky run feeds Theorem 4 and its corollaries; every plan is replayed by
// the independent validator before its count is compared with a bound.
#include "checkers/bound_checkers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/free_space.hpp"
#include "tilt/plan/sticky_target.hpp"

namespace tilt::checkers {

std::uint64_t free_space_diameter(const World& world) {
  std::uint64_t best = 0;
  for (auto s : world.free_cells()) {
    const auto dist = plan::free_space_distances(world, {s});
    for (auto t : world.free_cells())
      if (dist[static_cast<std::size_t>(t)] > 0) best = std::max<std::uint64_t>(best, static_cast<std::uint64_t>(dist[static_cast<std::size_t>(t)]));
  }
  return best;
}

// A run a limit stopped is skipped, not counted as a violation (a planner that gave up
// otherwise is reported).
template <class Measure>
bool stopped_by_limit(const Measure& m) {
  switch (m.stop_reason) {
    case StopReason::Time:
    case StopReason::Nodes:
    case StopReason::Memory:
    case StopReason::Horizon:
    case StopReason::StoreFull:
    case StopReason::Stopped: return m.status == plan::Status::LimitReached;
    case StopReason::None:
    case StopReason::DiedOut: return false;
  }
  return false;
}

CollectAbMeasure measure_collect_ab(const World& world, plan::PairStrategy strategy, std::uint64_t seed,
                                    const Limits& limits) {
  CollectAbMeasure m;
  const Model model{MoveKind::Discrete, ParticleSize::Small, false};
  const Engine engine(world, model);
  m.n = static_cast<std::int64_t>(world.width()) * world.height() * world.layers();
  m.longest_side = std::max({world.width(), world.height(), world.layers()});
  m.free_cells = world.free_count();
  const Bitset start = engine.start();
  m.particles = static_cast<std::int64_t>(start.count());
  const auto r = plan::collect_ab(engine, start, strategy, seed, limits);
  m.status = r.status;
  m.stop_reason = r.stop_reason;
  m.seconds = r.seconds;
  if (r.status != plan::Status::Found) {
    m.reason = r.note.empty() ? plan::to_string(r.status) : r.note;
    return m;
  }
  m.commands = r.plan.size();
  m.pairs = r.pairs.size();
  const auto dirs = static_cast<std::uint64_t>(world.directions().size());
  std::uint64_t sum = 0;
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const auto& p = r.pairs[k];
    sum += p.commands;
    m.max_pair_commands = std::max(m.max_pair_commands, p.commands);
    m.max_pair_steps = std::max(m.max_pair_steps, p.iterations * dirs * static_cast<std::uint64_t>(m.free_cells) + p.commands);
    const double d0 = p.distance;
    const double refined = static_cast<double>(m.longest_side) * d0 * (d0 + 1) / 2;
    const double ratio = refined > 0 ? static_cast<double>(p.commands) / refined : (p.commands ? INFINITY : 0);
    if (k == 0 || ratio > m.max_refined_ratio) {
      m.max_refined_ratio = ratio;
      m.worst_refined_pair = k;
      m.worst_refined_commands = p.commands;
      m.worst_refined_bound = refined;
    }
  }
  if (sum != m.commands) {
    m.reason = "per-pair command counts do not add up to the plan length";
    return m;
  }
  const auto v = validate(world, model, r.plan, Goal{GoalKind::Collect, std::nullopt, std::nullopt});
  m.valid = v.ok;
  if (!v.ok) m.reason = "validator: " + v.reason;
  return m;
}

StickyMeasure measure_sticky(const World& world, const Limits& limits) {
  StickyMeasure m;
  const Model model{MoveKind::Discrete, ParticleSize::Large, true};
  const Engine engine(world, model);
  m.n = static_cast<std::int64_t>(world.width()) * world.height() * world.layers();
  m.side = std::max({world.width(), world.height(), world.layers()});
  m.diameter = free_space_diameter(world);
  const Bitset start = engine.start();
  m.particles = static_cast<std::int64_t>(start.count());
  {
    const auto dist = plan::free_space_distances(world, world.targets());
    for (auto i : world.free_cells())
      m.eccentricity = std::max<std::uint64_t>(m.eccentricity, dist[static_cast<std::size_t>(i)] < 0 ? 0 : static_cast<std::uint64_t>(dist[static_cast<std::size_t>(i)]));
  }
  plan::PlanResult r;
  try {
    r = plan::collect_sticky(engine, start, limits);
  } catch (const std::logic_error& e) {
    m.reason = std::string("planner's own check failed: ") + e.what();
    return m;
  }
  m.status = r.status;
  m.stop_reason = r.stop_reason;
  m.seconds = r.seconds;
  if (r.status != plan::Status::Found) {
    m.reason = r.note.empty() ? plan::to_string(r.status) : r.note;
    return m;
  }
  m.commands = r.plan.size();
  const auto v = validate(world, model, r.plan, Goal{GoalKind::Collect, std::nullopt, std::nullopt});
  m.valid = v.ok;
  if (!v.ok) m.reason = "validator: " + v.reason;
  return m;
}

const std::vector<std::string>& checker_names() {
  static const std::vector<std::string> names = {"theorem1_pair",   "theorem1_refined", "theorem2_work",
                                                 "theorem3_swarm",  "theorem4_sticky",  "corollary5_nxn",
                                                 "corollary6_square"};
  return names;
}

void summarise(CheckerReport& report) {
  report.holds = true;
  report.max_ratio = 0;
  std::vector<double> xs, ys;
  std::map<std::string, std::vector<const BoundRun*>> by_family;
  for (const auto& r : report.runs) {
    report.holds = report.holds && r.holds;
    report.max_ratio = std::max(report.max_ratio, r.ratio);
    xs.push_back(r.x);
    ys.push_back(r.observed);
    by_family[r.family].push_back(&r);
  }
  report.fit = fit_log_log(xs, ys);
  report.families.clear();
  for (const auto& [family, runs] : by_family) {
    FamilyGrowth g;
    g.family = family;
    g.runs = runs.size();
    std::vector<double> fx, fy;
    g.x_min = INFINITY;
    for (const auto* r : runs) {
      g.max_ratio = std::max(g.max_ratio, r->ratio);
      fx.push_back(r->x), fy.push_back(r->observed);
      g.x_min = std::min(g.x_min, r->x), g.x_max = std::max(g.x_max, r->x);
    }
    g.fit = fit_log_log(fx, fy);
    for (const auto* r : runs)
      if (r->x > 0) g.max_scaled = std::max(g.max_scaled, r->observed / std::pow(r->x, report.bound_exponent));
    g.exceeds_bound_exponent = g.fit.valid && g.fit.points >= 3 && g.fit.ci_low > report.bound_exponent;
    report.families.push_back(std::move(g));
  }
}

namespace {

// Family size parameters for a sweep: geometric steps (ratio ~1.4) from lo to hi.
std::vector<int> size_steps(int lo, int hi) {
  std::vector<int> out;
  double s = lo;
  while (static_cast<int>(std::lround(s)) <= hi) {
    const int v = static_cast<int>(std::lround(s));
    if (out.empty() || v != out.back()) out.push_back(v);
    s *= 1.4;
  }
  if (out.empty() || out.back() != hi) out.push_back(hi);
  return out;
}

struct Range { int lo, hi; };

// Default size ranges per family (the family's own parameter), chosen so that n spans at
// least a decade; quick ranges keep the whole --quick sweep near a minute.
Range default_range(const std::string& family, bool quick, bool sticky) {
  // Sticky runs are validated by the reference simulator, whose large-particle step is
  // quadratic in m: their ranges stop near a few hundred particles.
  if (family == "polyomino") return quick ? Range{8, 120} : Range{10, sticky ? 400 : 1200};
  if (family == "maze") return quick ? Range{2, 8} : Range{2, sticky ? 13 : 24};
  if (family == "comb") return quick ? Range{2, 10} : Range{2, sticky ? 16 : 30};
  if (family == "spiral") return quick ? Range{3, 15} : Range{3, sticky ? 28 : 44};
  if (family == "rooms") return quick ? Range{1, 3} : Range{1, sticky ? 4 : 8};
  if (family == "vascular") return quick ? Range{8, 28} : Range{8, sticky ? 40 : 80};
  if (family == "square") return quick ? Range{3, 14} : Range{3, 30};
  if (family == "filled_square") return quick ? Range{3, 15} : Range{3, 31};
  return quick ? Range{3, 8} : Range{3, 20};
}

const std::vector<std::string> collect_families = {"polyomino", "maze", "comb", "spiral", "rooms", "vascular", "square"};

BoundRun base_run(const std::string& family, int size, std::uint64_t seed, const World& w) {
  BoundRun r;
  r.family = family;
  r.size = size;
  r.seed = seed;
  r.width = w.width();
  r.height = w.height();
  r.free_cells = w.free_count();
  r.particles = static_cast<std::int64_t>(w.particles().size());
  return r;
}

void finish_run(BoundRun& r, bool valid, const std::string& reason, const World& w) {
  r.valid = valid;
  r.ratio = r.bound > 0 ? r.observed / r.bound : (r.observed > 0 ? INFINITY : 0);
  r.holds = valid && r.observed <= r.bound;
  if (!r.holds) {
    r.note = !valid ? reason : "observed " + std::to_string(static_cast<std::uint64_t>(r.observed)) + " > bound " +
                                   std::to_string(static_cast<std::uint64_t>(r.bound));
    r.world_tilt = io::format_tilt(w);
  }
}

bool wanted(const SweepOptions& o, const std::string& checker) {
  return o.checkers.empty() || std::find(o.checkers.begin(), o.checkers.end(), checker) != o.checkers.end();
}

}  // namespace

namespace {

void check_names(const SweepOptions& o) {
  for (const auto& c : o.checkers)
    if (std::find(checker_names().begin(), checker_names().end(), c) == checker_names().end())
      throw std::invalid_argument("unknown checker '" + c + "'");
  for (const auto& f : o.families)
    if (!generate::is_family(f)) throw std::invalid_argument("unknown family '" + f + "'");
}

bool any_collect(const SweepOptions& o) {
  return wanted(o, "theorem1_pair") || wanted(o, "theorem1_refined") || wanted(o, "theorem2_work") ||
         wanted(o, "theorem3_swarm");
}

std::vector<std::string> families_or(const SweepOptions& o, const std::vector<std::string>& defaults) {
  if (o.families.empty()) return defaults;
  std::vector<std::string> out;
  for (const auto& f : o.families)
    if (std::find(defaults.begin(), defaults.end(), f) != defaults.end()) out.push_back(f);
  return out;
}

std::vector<int> sizes_for(const SweepOptions& o, const std::string& f, bool sticky) {
  const Range d = default_range(f, o.quick, sticky);
  return size_steps(o.min_size.value_or(d.lo), std::max(o.min_size.value_or(d.lo), o.max_size.value_or(d.hi)));
}

// CollectAB with every pair rule on each seed of one family size: Theorems 1-3.
void collect_unit(const SweepOptions& o, const BoundUnit& u, BoundUnitRuns& out) {
  const int seeds = std::max(1, o.seeds);
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
    World w = generate::generate(u.family, u.size, seed);
    for (auto strategy : plan::all_pair_strategies) {
      // Furthest pair costs O(m^2) per pair choice: keep it to small swarms.
      if (strategy == plan::PairStrategy::Furthest && w.free_count() > (o.quick ? 150 : 500)) continue;
      const auto m = measure_collect_ab(w, strategy, seed, o.limits);
      if (stopped_by_limit(m)) {
        for (auto* name : {"theorem1_pair", "theorem1_refined", "theorem2_work", "theorem3_swarm"})
          if (wanted(o, name)) ++out.skipped[name];
        continue;
      }
      const bool ok = m.status == plan::Status::Found && m.valid;
      const double n = static_cast<double>(m.n);
      const double dirs = static_cast<double>(w.directions().size());
      BoundRun r = base_run(u.family, u.size, seed, w);
      r.strategy = std::string(plan::to_string(strategy));
      r.status = plan::to_string(m.status);
      r.particles = m.particles;
      r.x = n;
      if (wanted(o, "theorem1_pair")) {
        BoundRun a = r;
        a.observed = static_cast<double>(m.max_pair_commands);
        a.bound = n * n * n;
        finish_run(a, ok, m.reason, w);
        out.runs["theorem1_pair"].push_back(std::move(a));
      }
      if (wanted(o, "theorem1_refined")) {
        BoundRun a = r;
        // per run: the pair closest to (or above) its own refined bound
        a.observed = static_cast<double>(m.worst_refined_commands);
        a.bound = m.worst_refined_bound;
        finish_run(a, ok, m.reason, w);
        if (!a.holds && ok) a.note += " (pair " + std::to_string(m.worst_refined_pair) + ")";
        out.runs["theorem1_refined"].push_back(std::move(a));
      }
      if (wanted(o, "theorem2_work")) {
        BoundRun a = r;
        a.observed = static_cast<double>(m.max_pair_steps);
        a.bound = (dirs + 1) * n * n * n;
        finish_run(a, ok, m.reason, w);
        out.runs["theorem2_work"].push_back(std::move(a));
      }
      if (wanted(o, "theorem3_swarm")) {
        BoundRun a = r;
        a.observed = static_cast<double>(m.commands);
        a.bound = static_cast<double>(m.particles) * n * n * n;
        finish_run(a, ok, m.reason, w);
        out.runs["theorem3_swarm"].push_back(std::move(a));
      }
    }
  }
}

// One sticky-target run against m D; x_kind: 0 = m D, 1 = side, 2 = m.
void sticky_run(const SweepOptions& o, const std::string& checker, const std::string& label, const World& w, int size,
                std::uint64_t seed, int x_kind, BoundUnitRuns& out) {
  const auto m = measure_sticky(w, o.limits);
  if (stopped_by_limit(m)) {
    ++out.skipped[checker];
    return;
  }
  BoundRun r = base_run(label, size, seed, w);
  r.status = plan::to_string(m.status);
  r.particles = m.particles;
  r.observed = static_cast<double>(m.commands);
  r.bound = static_cast<double>(m.particles) * static_cast<double>(m.diameter);
  r.x = x_kind == 0 ? r.bound : x_kind == 1 ? static_cast<double>(m.side) : static_cast<double>(m.particles);
  finish_run(r, m.status == plan::Status::Found && m.valid, m.reason, w);
  out.runs[checker].push_back(std::move(r));
}

}  // namespace

std::vector<BoundUnit> bound_units(const SweepOptions& o) {
  check_names(o);
  std::vector<BoundUnit> units;
  if (any_collect(o))
    for (const auto& family : families_or(o, collect_families))
      for (int size : sizes_for(o, family, false)) units.push_back({"collect_ab", family, size});
  if (wanted(o, "theorem4_sticky"))
    for (const auto& family : families_or(o, collect_families))
      for (int size : sizes_for(o, family, true)) units.push_back({"theorem4_sticky", family, size});
  if (wanted(o, "corollary5_nxn"))
    for (const std::string variant : {"square", "square_0.2", "spiral"}) {
      const std::string family = variant == "spiral" ? "spiral" : "square";
      if (!o.families.empty() && std::find(o.families.begin(), o.families.end(), family) == o.families.end()) continue;
      for (int size : sizes_for(o, "square", true)) units.push_back({"corollary5_nxn", variant, size});
    }
  if (wanted(o, "corollary6_square") &&
      (o.families.empty() || std::find(o.families.begin(), o.families.end(), "filled_square") != o.families.end())) {
    std::vector<int> odd;
    for (int size : sizes_for(o, "filled_square", true))
      if (odd.empty() || (size | 1) != odd.back()) odd.push_back(size | 1);
    for (int size : odd) units.push_back({"corollary6_square", "filled_square", size});
  }
  return units;
}

BoundUnitRuns run_bound_unit(const SweepOptions& o, const BoundUnit& u) {
  BoundUnitRuns out;
  if (o.progress) o.progress(u.kind, u.family, u.size);
  const int seeds = std::max(1, o.seeds);
  if (u.kind == "collect_ab") {
    collect_unit(o, u, out);
  } else if (u.kind == "theorem4_sticky") {
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
      generate::FamilyOptions fo;
      fo.target = generate::TargetPlacement::Random;
      const World w = generate::generate(u.family, u.size, seed, fo);
      if (!w.particles().empty()) sticky_run(o, u.kind, u.family, w, u.size, seed, 0, out);
    }
  } else if (u.kind == "corollary5_nxn") {
    // n x n worlds: the empty square and random obstacles (density 0.2), target in a
    // corner (the worst place in the empty square); spirals fill an n x n box with a
    // corridor of length ~n^2/2 (D = Theta(n^2)).
    const std::string& variant = u.family;
    const int variant_seeds = variant == "square_0.2" ? seeds : 1;  // the others do not depend on the seed
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(variant_seeds); ++seed) {
      generate::FamilyOptions fo;
      fo.density = variant == "square_0.2" ? 0.2 : 0.0;
      fo.target = variant == "spiral" ? generate::TargetPlacement::Centre : generate::TargetPlacement::Corner;
      const World w = generate::generate(variant == "spiral" ? "spiral" : "square", u.size, seed, fo);
      if (!w.particles().empty()) sticky_run(o, u.kind, variant, w, u.size, seed, 1, out);
    }
  } else if (u.kind == "corollary6_square") {
    sticky_run(o, u.kind, "filled_square", generate::filled_square(u.size), u.size, 1, 2, out);
  } else {
    throw std::invalid_argument("unknown bound unit '" + u.kind + "'");
  }
  return out;
}

std::vector<CheckerReport> join_bound_units(const SweepOptions& o, const std::vector<BoundUnitRuns>& units) {
  std::map<std::string, CheckerReport> reports;
  auto define = [&](const std::string& name, std::string theorem, std::string bound, std::string x_label,
                    std::string y_label, double exponent) {
    CheckerReport& r = reports[name];
    r.name = name;
    r.theorem = std::move(theorem);
    r.bound = std::move(bound);
    r.x_label = std::move(x_label);
    r.y_label = std::move(y_label);
    r.bound_exponent = exponent;
  };
  define("theorem1_pair", "Theorem 1", "CollectAB commands per pair <= n^3, n = width x height", "n = width x height",
          "largest per-pair command count", 3);
  define("theorem1_refined", "Theorem 1 (proof)", "CollectAB commands per pair <= max(W,H) d0 (d0+1) / 2",
           "n = width x height", "largest per-pair command count", 3);
  define("theorem2_work", "Theorem 2", "CollectAB elementary steps per pair <= (|dirs|+1) n^3", "n = width x height",
          "largest per-pair steps (rounds x |dirs| x F + commands)", 3);
  define("theorem3_swarm", "Theorem 3", "Alg. 2 commands for the swarm <= m n^3", "n = width x height",
          "commands for the whole swarm", 3);
  define("theorem4_sticky", "Theorem 4", "sticky target, large particles: commands <= m D, D = free-space diameter",
          "m x D", "commands", 1);
  define("corollary5_nxn", "Corollary 5", "n x n world, sticky target: commands <= m D (<= 2 n^3 without obstacles)",
          "n (side)", "commands", 3);
  define("corollary6_square", "Corollary 6", "filled square around a sticky target: commands <= m D = O(m^{3/2})",
          "m (particles)", "commands", 1.5);
  for (const auto& u : units) {
    for (const auto& [name, runs] : u.runs)
      reports[name].runs.insert(reports[name].runs.end(), runs.begin(), runs.end());
    for (const auto& [name, n] : u.skipped) reports[name].skipped += n;
  }
  std::vector<CheckerReport> out;
  for (const auto& name : checker_names()) {
    if (!wanted(o, name)) continue;
    auto& r = reports[name];
    summarise(r);
    if (r.skipped) r.note = std::to_string(r.skipped) + " runs stopped by limits (not counted)";
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<CheckerReport> check_bounds(const SweepOptions& o) {
  std::vector<BoundUnitRuns> runs;
  for (const auto& u : bound_units(o)) runs.push_back(run_bound_unit(o, u));
  return join_bound_units(o, runs);
}

}  // namespace tilt::checkers
