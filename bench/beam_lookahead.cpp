// One backward beam (plan::beam_collect) on a world, with or without the look-ahead score
// (BeamOptions::lookahead_*), then the full post-optimisation (shorten_plan): the
// measurements of docs/algorithms.md, "The thorough planner" (issue 23, fifth session).
//   beam_lookahead WORLD WIDTH [POOL [LEVELS [MISSING [LAMBDA [SAMPLES [COVER_WEIGHT]]]]]]
// POOL 0: the plain beam. WORLD: a .map/.png path (largest component, every cell full,
// small particles, discrete moves). Prints the raw and the post-optimised length with the
// CPU seconds of each; both plans are replayed by checkers::validate.
//   beam_lookahead WORLD thorough [SECONDS [EVERY [SAMPLES [MEET_POOL [FIRST [IDLE [PRUNE]]]]]]]
// runs thorough_collect (ThoroughOptions::lookahead_every, lookahead_samples, meet_pool, lookahead_first, lookahead_idle, lookahead_prune) instead;
//   beam_lookahead WORLD meet [WIDTH [SAMPLES [PRUNE]]]
// one meeting beam with the fast heuristic's plan as incumbent, pruned by the look-ahead or not.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace {
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
}  // namespace

int main(int argc, char** argv) {
  using namespace tilt;
  if (argc < 3) {
    std::fprintf(stderr, "usage: beam_lookahead WORLD WIDTH [POOL [LEVELS [MISSING [LAMBDA [SAMPLES [COVER_WEIGHT]]]]]]\n");
    return 1;
  }
  io::ReadOptions ro;
  ro.largest_component = true;
  const World world = io::read_world(argv[1], ro);
  const Engine engine(world, Model{});
  const Bitset start = engine.start();
  if (std::string(argv[2]) == "thorough") {  // beam_lookahead WORLD thorough SECONDS EVERY SAMPLES
    plan::ThoroughOptions to;
    if (argc > 4) to.lookahead_every = std::strtoul(argv[4], nullptr, 10);
    if (argc > 5) to.lookahead_samples = std::strtoul(argv[5], nullptr, 10);
    if (argc > 6) to.meet_pool = std::strtoul(argv[6], nullptr, 10) != 0;
    if (argc > 7) to.lookahead_first = std::strtoul(argv[7], nullptr, 10) != 0;
    if (argc > 8) to.lookahead_idle = std::strtoul(argv[8], nullptr, 10) != 0;
    if (argc > 9) to.lookahead_prune = std::strtoul(argv[9], nullptr, 10) != 0;
    Limits l;
    l.max_seconds = argc > 3 ? std::strtod(argv[3], nullptr) : 60;
    const double t0 = cpu_seconds();
    const auto r = plan::thorough_collect(engine, start, l, to);
    const bool ok = r.has_plan && checkers::validate(world, Model{}, r.plan, Goal{}).ok;
    std::printf("thorough %g s every %zu samples %zu meet_pool %d first %d idle %d prune %d: %zu (%.2f CPU s)%s\n%s\n", l.max_seconds, to.lookahead_every,
                to.lookahead_samples, to.meet_pool ? 1 : 0, to.lookahead_first ? 1 : 0, to.lookahead_idle ? 1 : 0, to.lookahead_prune ? 1 : 0, r.plan.size(), cpu_seconds() - t0, ok ? "" : " INVALID", r.note.c_str());
    return ok ? 0 : 3;
  }
  if (std::string(argv[2]) == "meet") {  // beam_lookahead WORLD meet WIDTH SAMPLES PRUNE: one meeting beam
    plan::BeamOptions g;                  // with the fast heuristic's plan as incumbent
    g.width = plan::greedy_width(world);
    g.fast = true;
    const auto inc = plan::beam_collect_shortened(engine, start, Limits{}, g);
    plan::BeamOptions o;
    o.width = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1000;
    o.incumbent = &inc.plan;
    Plan own;
    o.own_plan = &own;
    const bool prune = argc > 5 && std::strtoul(argv[5], nullptr, 10) != 0;
    if (prune) {
      o.lookahead_pool = 2 * o.width;
      o.lookahead_samples = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 128;
      o.lookahead_levels = 32;
      o.lookahead_lambda = 0;
      o.lookahead_prune = true;
      o.lookahead_missing = start.count() * 6 / 10;
    }
    const double t0 = cpu_seconds();
    const auto r = plan::beam_collect(engine, start, Limits{}, o);
    std::printf("meet width %zu prune %d: incumbent %zu, plan %zu, own %zu, depth reached %zu (%.2f CPU s) %s\n", o.width,
                prune ? 1 : 0, inc.plan.size(), r.has_plan ? r.plan.size() : 0, own.size(), r.nodes_expanded / o.width,
                cpu_seconds() - t0, r.note.c_str());
    return 0;
  }
  plan::BeamOptions o;
  o.width = std::strtoul(argv[2], nullptr, 10);
  if (argc > 3) o.lookahead_pool = std::strtoul(argv[3], nullptr, 10);
  if (argc > 4) o.lookahead_levels = std::strtoul(argv[4], nullptr, 10);
  if (argc > 5) o.lookahead_missing = std::strtoul(argv[5], nullptr, 10);
  if (argc > 6) o.lookahead_lambda = std::strtod(argv[6], nullptr);
  if (argc > 7) o.lookahead_samples = std::strtoul(argv[7], nullptr, 10);
  if (argc > 8) o.cover_weight = std::strtod(argv[8], nullptr);
  o.max_depth = 4000;  // a beam that wanders (the look-ahead ranked first can) gives up early
  const double t0 = cpu_seconds();
  const auto r = plan::beam_collect(engine, start, Limits{}, o);
  const double t1 = cpu_seconds();
  if (!r.has_plan) {
    std::printf("no plan: %s\n", r.note.c_str());
    return 2;
  }
  const auto shortened = plan::shorten_plan(engine, start, r.plan, Limits{});
  const double t2 = cpu_seconds();
  const bool ok = checkers::validate(world, Model{}, r.plan, Goal{}).ok &&
                  checkers::validate(world, Model{}, shortened, Goal{}).ok;
  std::printf("width %zu pool %zu levels %zu missing %zu lambda %g samples %zu: raw %zu (%.2f CPU s), shortened %zu (%.2f CPU s)%s\n",
              o.width, o.lookahead_pool, o.lookahead_levels, o.lookahead_missing, o.lookahead_lambda, o.lookahead_samples, r.plan.size(),
              t1 - t0, shortened.size(), t2 - t1, ok ? "" : " INVALID");
  return ok ? 0 : 3;
}
