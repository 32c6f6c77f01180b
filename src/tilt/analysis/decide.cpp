#include "tilt/analysis/decide.hpp"

#include <stdexcept>
#include <string>

#include "checkers/plan_validator.hpp"
#include "tilt/analysis/constrained_search.hpp"
#include "tilt/core/cell_text.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"

namespace tilt::analysis {

const char* answer_word(Verdict v) {
  switch (v) {
    case Verdict::Collectable: return "yes";
    case Verdict::NotCollectable: return "no";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {

// Exits or sensitive cells: an unmergeable pair, else the constrained search.
Analysis analyze_constrained(const World& world, const Model& model, const Limits& limits, const Goal& goal) {
  const Deadline clock(0);
  const Engine engine(world, model);
  Analysis a;
  a.facts.free_cells = world.free_count();
  a.facts.particles = static_cast<std::int32_t>(world.particles().size());
  const bool avoid = !world.sensitive_cells().empty() && !goal.ignore_sensitive;
  if (const auto pair = unmergeable_pair(engine, goal)) {
    a.verdict = Verdict::NotCollectable;
    a.reason = Reason::UnmergeablePair;
    a.witness_cells = {pair->first, pair->second};
    a.explanation = "the particles at " + cell_text(world, pair->first) + " and " + cell_text(world, pair->second) +
                    " cannot merge by commands that lose neither of them" +
                    (avoid ? " and leave neither on a sensitive cell" : "") +
                    " (no loss allowed), so the swarm cannot be collected";
    a.facts.seconds = clock.elapsed();
    return a;
  }
  const auto c = constrained_collect(engine, goal, limits);
  a.facts.configurations = c.nodes;
  using S = ConstrainedResult::Status;
  if (c.status == S::Found) {
    a.verdict = Verdict::Collectable;
    a.reason = c.plan.empty() ? Reason::AlreadyCollected : Reason::Found;
    a.plan = c.plan;
    a.explanation = "a collecting plan of " + std::to_string(c.plan.size()) +
                    " commands honours the loss allowance" + (avoid ? " and the sensitive cells" : "") +
                    " (shortest, breadth-first under the constraints)";
  } else if (c.status == S::Infeasible) {
    a.verdict = Verdict::NotCollectable;
    a.reason = Reason::Exhausted;
    a.witness_cells = c.witness_cells;
    a.explanation = c.explanation;
  } else {
    a.explanation = "a limit stopped the search under the constraints (" + std::string(to_string(c.stop_reason)) + ")";
  }
  a.facts.seconds = clock.elapsed();
  return a;
}

}  // namespace

Decision decide(const World& world, const Model& model, const Budget& budget, const Goal& goal) {
  const Budget::Scope scope(budget);
  Decision d;
  d.limits = budget.stage();
  if (!d.limits.max_memory_mb) d.limits.max_memory_mb = default_memory_mb;
  if (goal.allow_loss && world.exits().empty()) throw InputError("--allow-loss", 0, 0, "the world has no exit cells");
  d.model = model;
  d.sticky = model.sticky && model.large() && !world.targets().empty();
  // The memory limit covers the whole question, the world included.
  if (const std::uint64_t need = world.memory_bytes(); need > (d.limits.max_memory_mb << 20)) {
    Analysis& a = d.analysis;
    a.verdict = Verdict::Unknown;
    a.reason = Reason::LimitReached;
    a.facts.free_cells = world.free_count();
    a.facts.particles = static_cast<std::int32_t>(world.particles().size());
    a.explanation = "the world's own tables take " + std::to_string((need + (1 << 20) - 1) >> 20) +
                    " MiB, more than the memory limit of " + std::to_string(d.limits.max_memory_mb) +
                    " MiB, which covers the world too";
    d.stop_reason = StopReason::Memory;  // whatever the clock says: no time would make it fit
    d.peak_memory_mb = (need + (1 << 20) - 1) >> 20;
    return d;
  }
  d.analysis = constrained(world, goal) ? analyze_constrained(world, model, d.limits, goal) : analyze(world, model, d.limits);
  const Analysis& a = d.analysis;
  if (a.plan) {
    const auto v = checkers::validate(world, model, *a.plan, goal);
    if (!v.ok) throw std::runtime_error("the analysis found a plan that the validator rejects: " + v.reason);
    d.verified = true;
    d.add_upper_bound(a.plan->size(), "configuration_search");
  }
  if (a.facts.merge_lower_bound && *a.facts.merge_lower_bound > 0 && !constrained(world, goal))
    d.raise_lower_bound(static_cast<std::uint64_t>(*a.facts.merge_lower_bound), "pair_merge_distance");
  if (a.verdict == Verdict::Unknown) {
    StopReason why = StopReason::Memory;  // the pair graph or the search outgrew the memory limit
    if (d.limits.max_nodes && a.facts.configurations && *a.facts.configurations >= d.limits.max_nodes) why = StopReason::Nodes;
    else if (d.limits.max_seconds > 0 && a.facts.seconds >= d.limits.max_seconds * 0.95) why = StopReason::Time;
    d.stop_reason = budget.reason_for(why);
  }
  d.nodes_expanded = a.facts.configurations.value_or(0);
  if (a.facts.pair_graph_bytes_needed && a.facts.pair_graph_built)
    d.peak_memory_mb = (*a.facts.pair_graph_bytes_needed + (1u << 20) - 1) >> 20;
  d.seconds = a.facts.seconds;
  return d;
}

namespace {

nlohmann::json facts_json(const Facts& f) {
  nlohmann::json j;
  j["free_cells"] = f.free_cells;
  j["particles"] = f.particles;  // kept for scripts; `particle_count` at the top level
  j["particle_count"] = f.particles;
  j["components"] = f.components;
  j["particle_components"] = f.particle_components;
  auto opt = [&](const char* k, const auto& v) { j[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  opt("sccs", f.sccs);
  opt("closed_classes", f.closed_classes);
  opt("occupied_closed_classes", f.occupied_closed_classes);
  j["pair_graph_built"] = f.pair_graph_built;
  opt("pair_graph_bytes_needed", f.pair_graph_bytes_needed);
  opt("pairs", f.pairs);
  opt("mergeable_pairs", f.mergeable_pairs);
  opt("unmergeable_pairs", f.unmergeable_pairs);
  opt("max_merge_distance", f.max_merge_distance);
  opt("initial_pairs_mergeable", f.initial_pairs_mergeable);
  opt("reachable_pairs", f.reachable_pairs);
  opt("reachable_pairs_mergeable", f.reachable_pairs_mergeable);
  opt("every_configuration_collectable", f.every_configuration_collectable);
  opt("merge_lower_bound", f.merge_lower_bound);
  opt("configurations", f.configurations);
  j["seconds"] = rounded_seconds(f.seconds);
  return j;
}

}  // namespace

nlohmann::json to_json(const Decision& d, const World& w) {
  const Analysis& a = d.analysis;
  nlohmann::json j;
  model_json(j, d.model, d.sticky);
  j["free_cells"] = a.facts.free_cells;
  j["particle_count"] = a.facts.particles;
  j["verdict"] = std::string(to_string(a.verdict));
  j["answer"] = answer_word(a.verdict);
  j["reason"] = std::string(to_string(a.reason));
  j["explanation"] = a.explanation;
  nlohmann::json cells = nlohmann::json::array(), regions = nlohmann::json::array();
  for (auto c : a.witness_cells) cells.push_back(cell_json(w, c));
  for (const auto& r : a.witness_regions) {
    nlohmann::json region = nlohmann::json::array();
    for (auto c : r) region.push_back(cell_json(w, c));
    regions.push_back(std::move(region));
  }
  j["witness"] = {{"cells", cells}, {"regions", regions}};
  plan_json(j, a.plan, d.verified);
  j["plan_length"] = j["length"];  // the name before docs/json.md; `length` is the one to use
  j["limits"] = {{"max_nodes", d.limits.max_nodes}, {"max_memory_mb", d.limits.max_memory_mb}, {"max_seconds", d.limits.max_seconds}};
  j["facts"] = facts_json(a.facts);
  outcome_json(j, d);
  return j;
}

}  // namespace tilt::analysis
