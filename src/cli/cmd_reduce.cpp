// `tiltlab reduce FORMULA.cnf -o WORLD.tilt [--assignment "1 -2 3"] [--plan-out FILE]
// [--render FILE] [--json]`: the 3SAT -> full-tilt reduction (reductions/sat_to_tilt.hpp,
// docs/reductions.md). Writes the gadget world (designated particle as `; deliver X,Y`,
// the target as a T cell); with --assignment builds the forward certificate, replays it
// with the independent validator and writes it. `--verify` decides the formula with Z3
// (tilt::smt::solve_cnf) and the world by the reduction's own exhaustive search, and
// reports whether they agree: exit 10 satisfiable, 20 unsatisfiable, 30 when the search
// (or Z3) hit a limit, 2 if they disagree (a bug).
#include <fstream>
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "checkers/reduction_verifier.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "reductions/certificates.hpp"
#include "reductions/dimacs.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"
#include "tilt/core/cell_text.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/render/world_picture.hpp"

namespace tilt::cli {
namespace {

using namespace tilt::reductions;

struct ReduceOptions {
  std::string path;
  std::string out;
  std::string assignment;
  bool has_assignment = false;
  std::string plan_out;
  std::string render;
  bool verify = false;
  bool json = false;
  Limits limits{0, 2048, 0, 0};
};

const Model kModel{MoveKind::Maximal, ParticleSize::Large, false};

void write_plan(const std::string& path, const Plan& plan) {
  std::ofstream out(path);
  if (!out) throw InputError("--plan-out", 0, 0, "cannot write '" + path + "'");
  out << to_string(plan) << "\n";
}

int run_reduce(const ReduceOptions& o) {
  if (!o.verify && o.out.empty()) throw InputError("-o", 0, 0, "reduce needs -o WORLD.tilt (or --verify)");
  if (o.verify && o.has_assignment) throw InputError("--assignment", 0, 0, "--assignment does not combine with --verify");
  if (!o.plan_out.empty() && !o.has_assignment)
    throw InputError("--plan-out", 0, 0, "--plan-out needs --assignment (the plan is the certificate of an assignment)");
  const Cnf f = read_dimacs(o.path);
  Assignment a;
  if (o.has_assignment) a = parse_assignment(o.assignment, f.variables);
  const Reduction r = reduce(f, o.path);
  nlohmann::json j = checkers::reduction_json(r, o.path);
  if (!o.out.empty()) {
    io::write_world(r.world, o.out, io::Format::Tilt);
    j["world"] = o.out;
  }
  if (!o.render.empty()) {
    render::PictureOptions po;
    po.title = "3SAT gadget world of " + o.path;
    render::CellSet d{"designated particle", {r.designated}, std::nullopt, true};
    po.highlights.push_back(d);
    render::draw_world(o.render, r.world, kModel, po);
    j["render"] = o.render;
  }

  if (!o.verify) {
    std::string plan_note;
    if (o.has_assignment) {
      const auto c = checkers::certify_assignment(f, r, a);
      j.update(checkers::to_json(c));
      if (c.plan) {
        if (!o.plan_out.empty()) {
          write_plan(o.plan_out, *c.plan);
          j.erase("plan");
          j["plan_out"] = o.plan_out;
        }
        plan_note = "plan: " + (o.plan_out.empty() ? to_string(*c.plan) : o.plan_out) + " (" +
                    std::to_string(c.plan->size()) + " commands)\nverified: true\n";
      } else if (c.unsatisfied_clause) {
        plan_note = "no plan: clause " + std::to_string(*c.unsatisfied_clause) + " is not satisfied by the assignment\n";
      }
    }
    if (o.json) {
      print_json(j);
    } else {
      std::cout << "formula: " << o.path << " (" << f.variables << " variables, " << f.clauses.size() << " clauses, "
                << j["occurrences"].get<std::int64_t>() << " literal occurrences)\n"
                << "world: " << o.out << " (" << r.world.width() << " x " << r.world.height() << ", "
                << r.world.free_count() << " free cells, " << r.world.particles().size() << " particles)\n"
                << "designated: " << coordinates(r.world, r.designated) << "  target: " << coordinates(r.world, r.target) << "\n";
      if (o.has_assignment) std::cout << "assignment: " << to_string(a) << "\nsatisfied: " << (satisfies(f, a) ? "true" : "false") << "\n";
      std::cout << plan_note;
    }
    return exit_ok;
  }

  // --verify: Z3 on the formula, exhaustive search on the world, certificates replayed.
  const auto v = checkers::verify_reduction(f, r, command_budget(o.limits));
  j.update(checkers::to_json(v));
  if (o.json) {
    print_json(j);
  } else {
    std::cout << "formula: " << o.path << " (" << f.variables << " variables, " << f.clauses.size() << " clauses)\n"
              << "world: " << r.world.width() << " x " << r.world.height() << ", " << r.world.free_count()
              << " free cells, " << r.world.particles().size() << " particles\n"
              << "z3 on the formula: " << v.formula_result << "\n"
              << "exhaustive search of the world: " << j["world_result"].get<std::string>() << " (" << v.search.configurations
              << " configurations, " << format_seconds(v.search.seconds) << " s"
              << (v.search.limit.empty() ? "" : ", limit: " + v.search.limit) << ")\n";
    if (v.plan) {
      std::cout << "certificate: " << (v.plan_source == "search" ? "the search's shortest delivering plan" : "the forward plan of Z3's model")
              << ", " << v.plan->size() << " moves, verified: true\n"
              << "plan: " << to_string(*v.plan) << "\n";
      if (v.assignment) std::cout << "assignment: " << reductions::to_string(*v.assignment) << " (satisfies the formula)\n";
    }
    std::cout << "verdict: " << to_string(v.answer) << "\n";
  }
  switch (v.answer) {
    case checkers::ReductionVerdict::Answer::Satisfiable: return exit_yes;
    case checkers::ReductionVerdict::Answer::Unsatisfiable: return exit_no;
    case checkers::ReductionVerdict::Answer::Unknown: return exit_unknown;
    case checkers::ReductionVerdict::Answer::Disagree: break;
  }
  std::cerr << "tiltlab: internal error: Z3 says " << v.formula_result << " but the world is " << j["world_result"].get<std::string>()
            << "; please report\n";
  return exit_internal;
}

}  // namespace

void add_reduce(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ReduceOptions>();
  auto* cmd = app.add_subcommand(
      "reduce",
      "3SAT -> full tilt: a world where one designated particle can reach the target iff the formula is satisfiable");
  cmd->add_option("FORMULA", o->path, "DIMACS CNF file (any clause width)")->required();
  cmd->add_option("-o,--output", o->out, "Write the gadget world here (.tilt; '; deliver X,Y' names the designated particle)");
  cmd->add_option("--assignment", o->assignment, "DIMACS literals, e.g. \"1 -2 3\" (unmentioned variables are false): build its delivering plan")
      ->each([o](const std::string&) { o->has_assignment = true; });
  cmd->add_option("--plan-out", o->plan_out, "With --assignment: write the delivering plan (move letters) to this file");
  cmd->add_option("--render", o->render, "Draw the world (.svg, .png or .pdf by extension)");
  cmd->add_flag("--verify", o->verify,
                "Decide the formula with Z3 and the world by exhaustive search; exit 10 sat, 20 unsat, 30 limit, 2 disagree");
  add_limit_options(cmd, o->limits);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, &run] { run = [o] { return run_reduce(*o); }; });
}

}  // namespace tilt::cli
