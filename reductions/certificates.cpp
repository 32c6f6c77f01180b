#include "reductions/certificates.hpp"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "reductions/swarm.hpp"

namespace tilt::reductions {
namespace {

// Identity-ordered cells: D first, then the copies in Reduction::copies order.
std::vector<std::int32_t> start_cells(const Reduction& r) {
  std::vector<std::int32_t> cells{r.designated};
  for (const auto& c : r.copies) cells.push_back(c.start);
  return cells;
}

struct VecHash {
  std::size_t operator()(const std::vector<std::int32_t>& v) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (auto x : v) {
      h ^= static_cast<std::uint32_t>(x) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<std::size_t>(h);
  }
};

// BFS over the particles `cells` only (D first) until D stands on `goal`.
std::optional<Plan> local_route(const Swarm& swarm, const std::vector<std::int32_t>& cells, std::int32_t goal,
                                std::size_t max_states) {
  if (cells[0] == goal) return Plan{};
  std::unordered_map<std::vector<std::int32_t>, std::pair<std::size_t, std::uint8_t>, VecHash> seen;
  std::vector<std::vector<std::int32_t>> order{cells};
  seen.emplace(cells, std::make_pair(std::size_t{0}, std::uint8_t{255}));
  std::vector<std::size_t> parent{0};
  std::vector<std::uint8_t> move{255};
  for (std::size_t head = 0; head < order.size() && order.size() < max_states; ++head) {
    for (auto d : swarm.world().directions()) {
      auto next = order[head];
      swarm.apply(next, d);
      if (seen.count(next)) continue;
      seen.emplace(next, std::make_pair(head, static_cast<std::uint8_t>(d)));
      order.push_back(next);
      parent.push_back(head);
      move.push_back(static_cast<std::uint8_t>(d));
      if (next[0] == goal) {
        Plan p;
        for (std::size_t i = order.size() - 1; i != 0; i = parent[i]) p.push_back(static_cast<Direction>(move[i]));
        std::reverse(p.begin(), p.end());
        return p;
      }
    }
  }
  return std::nullopt;
}

// 0 = uncommitted, 1 = left (true) valve, 2 = right (false) valve.
int side_of(const ChooserCopy& c, std::int32_t cell) {
  if (std::find(c.left_valve.begin(), c.left_valve.end(), cell) != c.left_valve.end()) return 1;
  if (std::find(c.right_valve.begin(), c.right_valve.end(), cell) != c.right_valve.end()) return 2;
  return 0;
}

// Replays the plan and returns each copy's committed side (first valve cell visited).
std::vector<int> committed_sides(const Reduction& r, const Plan& plan) {
  const Swarm swarm(r.world);
  auto cells = start_cells(r);
  std::vector<int> side(r.copies.size(), 0);
  for (auto d : plan) {
    swarm.apply(cells, d);
    for (std::size_t k = 0; k < r.copies.size(); ++k)
      if (side[k] == 0) side[k] = side_of(r.copies[k], cells[k + 1]);
  }
  return side;
}

}  // namespace

ForwardPlan forward_plan(const Reduction& r, const Assignment& a) {
  ForwardPlan out;
  Plan plan;
  for (int rank = 1; rank <= r.ranks; ++rank) {
    const auto v = static_cast<std::size_t>(r.variable_of[static_cast<std::size_t>(rank)]);
    const bool value = v < a.size() && a[v];
    plan.push_back(value ? Direction::Left : Direction::Right);
    plan.push_back(Direction::Down);
  }
  for (auto d : {Direction::Left, Direction::Down, Direction::Right, Direction::Down}) plan.push_back(d);

  const Swarm swarm(r.world);
  auto cells = start_cells(r);
  swarm.apply(cells, plan);
  for (std::size_t j = 0; j < r.clauses.size(); ++j) {
    const std::int32_t goal = j + 1 < r.clauses.size() ? r.clauses[j + 1].entry : r.target;
    std::vector<std::int32_t> local{cells[0]};
    std::vector<std::size_t> ids;
    for (const auto& b : r.clauses[j].branches) {
      local.push_back(cells[b.copy + 1]);
      ids.push_back(b.copy);
    }
    const auto route = local_route(swarm, local, goal, 2'000'000);
    if (!route) {
      out.reason = r.clauses[j].formula_clause < 0
                       ? std::string("the gate cannot be passed (internal error)")
                       : "clause " + std::to_string(r.clauses[j].formula_clause + 1) + " has no true literal";
      return out;
    }
    plan.insert(plan.end(), route->begin(), route->end());
    swarm.apply(cells, *route);
  }
  if (r.clauses.empty()) {  // no clause at all: D only climbs the final column
    const auto route = local_route(swarm, {cells[0]}, r.target, 1000);
    if (!route) {
      out.reason = "the target cannot be reached (internal error)";
      return out;
    }
    plan.insert(plan.end(), route->begin(), route->end());
  }
  out.ok = true;
  out.plan = std::move(plan);
  return out;
}

Assignment decode_plan(const Reduction& r, const Plan& plan) {
  const auto side = committed_sides(r, plan);
  Assignment a(static_cast<std::size_t>(r.formula.variables) + 1, false);
  std::vector<bool> done(a.size(), false);
  for (std::size_t k = 0; k < r.copies.size(); ++k) {
    const auto v = static_cast<std::size_t>(r.copies[k].variable);
    if (v == 0 || done[v]) continue;
    done[v] = true;
    a[v] = side[k] == 1;
  }
  return a;
}

bool copies_synchronised(const Reduction& r, const Plan& plan) {
  const auto side = committed_sides(r, plan);
  std::unordered_map<int, int> first;
  for (std::size_t k = 0; k < r.copies.size(); ++k) {
    const int key = r.copies[k].rank;
    auto [it, fresh] = first.emplace(key, side[k]);
    if (!fresh && it->second != side[k]) return false;
  }
  return true;
}

}  // namespace tilt::reductions
