// Replay with multiplicities: each occupied cell's count moves to where Engine::track
// sends that cell's particle (small particles in one cell move together and merge).
#include "tilt/render/frames.hpp"

#include <stdexcept>

namespace tilt::render {

Replayer::Replayer(const Engine& engine)
    : engine_(&engine), count_(static_cast<std::size_t>(engine.world().grid_size()), 0) {
  config_ = engine.start(&delivered_);
  config_.for_each([&](std::size_t i) { count_[i] = 1; });
}

void Replayer::step(Direction d) {
  Bitset before = config_;
  std::vector<std::pair<std::int32_t, std::int32_t>> moved;
  before.for_each([&](std::size_t i) {
    const auto j = engine_->track(before, static_cast<std::int32_t>(i), d);
    moved.emplace_back(j, count_[i]);
    count_[i] = 0;
  });
  delivered_ += engine_->apply(config_, d);
  for (auto [j, c] : moved)
    if (j != no_cell) count_[static_cast<std::size_t>(j)] += c;
  ++steps_;
  last_ = d;
}

Frame Replayer::frame() const {
  Frame f;
  f.step = steps_;
  f.command = last_;
  f.config = config_;
  f.delivered = delivered_;
  config_.for_each([&](std::size_t i) { f.occupied.emplace_back(static_cast<std::int32_t>(i), count_[i]); });
  return f;
}

std::vector<std::size_t> frame_steps(std::size_t plan_length, std::size_t every) {
  std::vector<std::size_t> out{0};
  if (every > 0)
    for (std::size_t s = every; s < plan_length; s += every) out.push_back(s);
  if (plan_length > 0) out.push_back(plan_length);
  return out;
}

std::vector<Frame> replay_frames(const Engine& engine, const Plan& plan, const std::vector<std::size_t>& steps) {
  std::vector<Frame> out;
  Replayer r(engine);
  std::size_t next = 0;
  for (std::size_t k = 0; k <= plan.size() && next < steps.size(); ++k) {
    if (k > 0) r.step(plan[k - 1]);
    while (next < steps.size() && steps[next] == k) {
      out.push_back(r.frame());
      ++next;
    }
    if (next < steps.size() && steps[next] < k) throw std::invalid_argument("replay_frames: steps must increase");
  }
  if (next < steps.size()) throw std::invalid_argument("replay_frames: step beyond the plan");
  return out;
}

std::vector<std::size_t> unique_counts(const Engine& engine, const Plan& plan) {
  std::vector<std::size_t> out;
  out.reserve(plan.size() + 1);
  Bitset c = engine.start();
  out.push_back(c.count());
  for (Direction d : plan) {
    engine.apply(c, d);
    out.push_back(c.count());
  }
  return out;
}

}  // namespace tilt::render
