// Slip trials (slip.hpp): groups of particles (a small particle merged from several keeps
// their count) moved by unit steps with per-group random failures.
#include "tilt/core/slip.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <vector>

namespace tilt {
namespace {

struct Group {
  std::int32_t cell;
  std::uint32_t count;
  bool gone = false;  // lost through an exit or delivered by a sticky target
};

struct Trial {
  const World& w;
  bool large, sticky;
  std::vector<Group> groups;
  std::uint64_t lost = 0;

  // One unit step of the groups marked in `moving`; returns which of them moved.
  std::vector<bool> unit_step(Direction d, const std::vector<bool>& moving) {
    std::vector<bool> moves(groups.size(), false);
    for (std::size_t g = 0; g < groups.size(); ++g)
      moves[g] = moving[g] && !groups[g].gone && w.neighbour(groups[g].cell, d) != no_cell;
    if (large) {
      // A group stays when the cell ahead holds one that stays (spread back from the stayers).
      std::map<std::int32_t, std::size_t> at;
      std::vector<std::size_t> stayers;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        if (groups[g].gone) continue;
        at[groups[g].cell] = g;
        if (!moves[g]) stayers.push_back(g);
      }
      while (!stayers.empty()) {
        const std::int32_t behind = w.neighbour(groups[stayers.back()].cell, opposite(d));
        stayers.pop_back();
        if (behind == no_cell) continue;
        const auto it = at.find(behind);
        if (it != at.end() && moves[it->second]) {
          moves[it->second] = false;
          stayers.push_back(it->second);
        }
      }
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (!moves[g]) continue;
      Group& x = groups[g];
      x.cell = w.neighbour(x.cell, d);
      if (w.is_exit(x.cell)) {
        x.gone = true;
        lost += x.count;
      } else if (sticky && w.is_target(x.cell)) {
        x.gone = true;
      }
    }
    return moves;
  }

  void merge_small() {
    if (large) return;
    std::map<std::int32_t, std::size_t> first;
    std::vector<Group> kept;
    for (const auto& g : groups) {
      if (g.gone) continue;
      const auto [it, fresh] = first.emplace(g.cell, kept.size());
      if (fresh)
        kept.push_back(g);
      else
        kept[it->second].count += g.count;
    }
    groups = std::move(kept);
  }
};

}  // namespace

std::pair<double, double> wilson_interval(std::uint64_t successes, std::uint64_t trials) {
  const double z = 1.959963984540054, n = static_cast<double>(trials), p = static_cast<double>(successes) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom;
  // The interval holds the estimate; rounding must not push an end past it (or past 0, 1).
  return {std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

SlipStats slip_trials(const World& world, const Model& model, const Plan& plan, double p, std::uint64_t trials,
                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution slips(std::clamp(p, 0.0, 1.0));
  const bool sticky = model.large() && model.sticky && !world.targets().empty();
  SlipStats s;
  s.p = p;
  s.seed = seed;
  s.trials = trials;
  double lost_sum = 0, unique_sum = 0;
  for (std::uint64_t t = 0; t < trials; ++t) {
    Trial tr{world, model.large(), sticky, {}, 0};
    for (auto c : world.particles()) {
      Group g{c, 1};
      if (world.is_exit(c)) {
        g.gone = true;
        ++tr.lost;
      } else if (sticky && world.is_target(c)) {
        g.gone = true;
      }
      tr.groups.push_back(g);
    }
    tr.merge_small();
    for (auto d : plan) {
      std::vector<bool> moving(tr.groups.size());
      if (!model.maximal()) {
        for (std::size_t g = 0; g < moving.size(); ++g) moving[g] = !slips(rng);
        tr.unit_step(d, moving);
      } else {
        std::fill(moving.begin(), moving.end(), true);
        while (true) {
          const auto moved = tr.unit_step(d, moving);
          if (std::none_of(moved.begin(), moved.end(), [](bool b) { return b; })) break;
          for (std::size_t g = 0; g < moving.size(); ++g)
            if (moved[g] && slips(rng)) moving[g] = false;
        }
      }
      tr.merge_small();
    }
    // The goal of Engine::collected: small one cell, large connected, sticky all delivered;
    // with exits at least one particle remains.
    std::vector<std::int32_t> cells;
    for (const auto& g : tr.groups)
      if (!g.gone) cells.push_back(g.cell);
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    bool done;
    if (sticky) {
      done = cells.empty();
    } else if (cells.size() <= 1) {
      done = !cells.empty() || world.exits().empty();
    } else if (!model.large()) {
      done = false;
    } else {
      std::vector<std::int32_t> stack{cells.front()}, seen{cells.front()};
      while (!stack.empty()) {
        const auto c = stack.back();
        stack.pop_back();
        for (auto d : world.directions()) {
          const auto n = world.neighbour(c, d);
          if (n == no_cell || !std::binary_search(cells.begin(), cells.end(), n) ||
              std::find(seen.begin(), seen.end(), n) != seen.end())
            continue;
          seen.push_back(n);
          stack.push_back(n);
        }
      }
      done = seen.size() == cells.size();
    }
    s.collected += done ? 1 : 0;
    lost_sum += static_cast<double>(tr.lost);
    unique_sum += static_cast<double>(cells.size());
  }
  if (trials) {
    s.probability = static_cast<double>(s.collected) / static_cast<double>(trials);
    std::tie(s.low, s.high) = wilson_interval(s.collected, trials);
    s.mean_lost = lost_sum / static_cast<double>(trials);
    s.mean_unique = unique_sum / static_cast<double>(trials);
  }
  return s;
}

}  // namespace tilt

namespace tilt {

std::string slip_line(const SlipStats& s) {
  std::ostringstream out;
  out << "p " << s.p << ", " << s.trials << " trials (seed " << s.seed << "): collected " << s.collected
      << " (probability " << s.probability << ", 95% interval " << s.low << " to " << s.high << "), mean lost "
      << s.mean_lost << ", mean unique " << s.mean_unique;
  return out.str();
}

}  // namespace tilt
