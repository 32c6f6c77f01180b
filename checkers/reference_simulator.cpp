#include "checkers/reference_simulator.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace tilt::checkers {

ReferenceSimulator::ReferenceSimulator(const World& world, Model model)
    : world_(&world), model_(model), sticky_(model.large() && model.sticky && !world.targets().empty()),
      exits_(false) {
  for (std::int32_t i = 0; i < world.grid_size(); ++i)
    if (world.kind(i) == CellKind::Exit) exits_ = true;
  for (auto i : world.particles()) {
    RefParticle p{world.cell(i), false, false};
    if (exit_at(p.cell))
      p.lost = true;
    else if (sticky_ && target_at(p.cell))
      p.delivered = true;
    particles_.push_back(p);
  }
}

bool ReferenceSimulator::free_at(Cell c) const {
  if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= world_->width() || c.y >= world_->height() || c.z >= world_->layers())
    return false;
  return world_->kind(world_->index(c)) != CellKind::Obstacle;
}

bool ReferenceSimulator::target_at(Cell c) const {
  return free_at(c) && world_->kind(world_->index(c)) == CellKind::Target;
}

bool ReferenceSimulator::exit_at(Cell c) const {
  return free_at(c) && world_->kind(world_->index(c)) == CellKind::Exit;
}

bool ReferenceSimulator::unit_step(Direction d) {
  const auto step = delta(d);
  auto ahead = [&](Cell c) { return Cell{c.x + step[0], c.y + step[1], c.z + step[2]}; };
  std::vector<bool> moves(particles_.size(), false);
  for (std::size_t k = 0; k < particles_.size(); ++k)
    moves[k] = particles_[k].active() && free_at(ahead(particles_[k].cell));
  if (model_.large()) {
    // A particle stays if the cell ahead is blocked or holds a particle that stays: spread
    // "stays" backwards from the particles that cannot move, one cell at a time.
    std::map<Cell, std::size_t> at;
    for (std::size_t k = 0; k < particles_.size(); ++k)
      if (particles_[k].active()) at[particles_[k].cell] = k;
    std::vector<std::size_t> stayers;
    for (std::size_t k = 0; k < particles_.size(); ++k)
      if (particles_[k].active() && !moves[k]) stayers.push_back(k);
    while (!stayers.empty()) {
      const Cell c = particles_[stayers.back()].cell;
      stayers.pop_back();
      const auto behind = at.find(Cell{c.x - step[0], c.y - step[1], c.z - step[2]});
      if (behind != at.end() && moves[behind->second]) {
        moves[behind->second] = false;
        stayers.push_back(behind->second);
      }
    }
  }
  bool any = false;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    if (!moves[k]) continue;
    any = true;
    particles_[k].cell = ahead(particles_[k].cell);
    if (exit_at(particles_[k].cell))
      particles_[k].lost = true;
    else if (sticky_ && target_at(particles_[k].cell))
      particles_[k].delivered = true;
  }
  return any;
}

void ReferenceSimulator::apply(Direction d) {
  if (!model_.maximal()) {
    unit_step(d);
    return;
  }
  while (unit_step(d)) {
  }
}

std::vector<Cell> ReferenceSimulator::occupied_cells() const {
  std::set<Cell> cells;
  for (const auto& p : particles_)
    if (p.active()) cells.insert(p.cell);
  return {cells.begin(), cells.end()};
}

std::size_t ReferenceSimulator::delivered() const {
  return static_cast<std::size_t>(std::count_if(particles_.begin(), particles_.end(), [](const RefParticle& p) { return p.delivered; }));
}

std::size_t ReferenceSimulator::lost() const {
  return static_cast<std::size_t>(std::count_if(particles_.begin(), particles_.end(), [](const RefParticle& p) { return p.lost; }));
}

bool ReferenceSimulator::collected() const {
  const auto cells = occupied_cells();
  if (sticky_) return cells.empty();
  if (cells.empty()) return !exits_;
  if (cells.size() == 1) return true;
  if (!model_.large()) return false;
  // Connected: flood fill over occupied cells by unit coordinate differences.
  std::set<Cell> left(cells.begin(), cells.end());
  std::vector<Cell> stack{cells.front()};
  left.erase(cells.front());
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (auto d : all_directions) {
      const auto [dx, dy, dz] = delta(d);
      const Cell n{c.x + dx, c.y + dy, c.z + dz};
      if (left.erase(n)) stack.push_back(n);
    }
  }
  return left.empty();
}

}  // namespace tilt::checkers
