// The runs of `tiltlab bench` through the collection front door (bench.hpp, collect_runs):
// one plan::collect call per run, its answer in plan::to_json's vocabulary.
#include "tilt/core/input_error.hpp"
#include "tilt/core/model.hpp"
#include "tilt/experiments/bench.hpp"
#include "tilt/plan/collect.hpp"

namespace tilt::experiments {
namespace {

// "collect_ab:random" -> {"collect_ab", "random"}.
std::pair<std::string, std::string> split_algorithm(const std::string& a) {
  const auto colon = a.find(':');
  if (colon == std::string::npos) return {a, ""};
  return {a.substr(0, colon), a.substr(colon + 1)};
}

Model make_model(const std::string& move, const std::string& particles) {
  Model m;
  m.move = *parse_move_kind(move);
  m.size = *parse_particle_size(particles);
  m.sticky = m.size == ParticleSize::Large;  // as `collect`: targets absorb large particles
  return m;
}

}  // namespace

RunKind collect_runs() {
  RunKind kind;
  kind.check = [](const std::string& algorithm) {
    const auto name = split_algorithm(algorithm).first;
    if (!plan::parse_algorithm(name))
      throw InputError("--algorithms", 0, 0,
                       (name.empty() ? std::string("no algorithm given") : "unknown algorithm '" + name + "'") + " (expected " +
                           plan::algorithm_names() + ")");
  };
  kind.run = [](const World& world, const RunSpec& r, const BenchSettings& settings) {
    const auto [name, strategy] = split_algorithm(r.algorithm);
    plan::CollectRequest request;
    request.algorithm = *plan::parse_algorithm(name);
    request.strategy = strategy;
    request.seed = r.seed;
    request.threads = settings.threads;
    request.progress = false;
    nlohmann::json out;
    try {
      const Budget budget(settings.limits);
      out = plan::to_json(plan::collect(world, make_model(r.model, r.particles), request, budget), world);
    } catch (const InputError& e) {  // the request does not fit this world or model
      out["status"] = "error";
      out["note"] = e.what();
    }
    return out;
  };
  return kind;
}

}  // namespace tilt::experiments
