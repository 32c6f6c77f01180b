// The replay page: tiltlab's trace (fast engine) plus the world and plan as JSON inside
// the HTML template (replay_template.html, embedded at build time).
#include "tilt/render/replay_page.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/replay_template.hpp"

namespace tilt::render {

std::uint32_t occupancy_hash(const std::vector<std::int32_t>& cells) {
  std::uint32_t h = 2166136261u;
  for (auto i : cells) h = (h ^ static_cast<std::uint32_t>(i)) * 16777619u;
  return h;
}

ReplayTrace replay_trace(const World& world, const Model& model, const Plan& plan, std::size_t budget) {
  ReplayTrace t;
  const Engine engine(world, model);
  const std::size_t n = plan.size();
  // Candidate checkpoints: the start, the end and up to 64 evenly spaced steps between.
  std::vector<std::size_t> candidates{0};
  const std::size_t inner = std::min<std::size_t>(64, n > 1 ? n - 1 : 0);
  for (std::size_t k = 1; k <= inner; ++k) candidates.push_back(k * n / (inner + 1));
  if (n > 0) candidates.push_back(n);
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::size_t next = 0, used = 0;

  std::size_t delivered = 0, lost = 0;
  Bitset config = engine.start(&delivered, &lost);
  // Initial particles per cell, so that merged small particles are lost by their number.
  std::vector<std::uint32_t> count(engine.has_exits() ? static_cast<std::size_t>(world.grid_size()) : 0, 0);
  if (engine.has_exits()) config.for_each([&](std::size_t i) { count[i] = 1; });
  std::vector<std::int32_t> cells;
  for (std::size_t k = 0; k <= n; ++k) {
    if (k > 0) {
      if (engine.has_exits()) lost += engine.apply_counted(config, count, plan[k - 1], &delivered);
      else delivered += engine.apply(config, plan[k - 1]);
    }
    cells.clear();
    bool on_sensitive = false;
    config.for_each([&](std::size_t i) {
      cells.push_back(static_cast<std::int32_t>(i));
      on_sensitive = on_sensitive || world.is_sensitive(static_cast<std::int32_t>(i));
    });
    t.unique.push_back(cells.size());
    t.hash.push_back(occupancy_hash(cells));
    t.delivered.push_back(delivered);
    t.lost.push_back(lost);
    if (k > 0 && on_sensitive) t.sensitive_steps.push_back(k);
    if (next < candidates.size() && candidates[next] == k) {
      bool must = k == 0 || k == n;
      if (must || used + cells.size() <= budget) {
        t.checkpoint_steps.push_back(k);
        t.checkpoint_cells.push_back(cells);
        used += cells.size();
      }
      ++next;
    }
  }
  t.collected = engine.collected(config);
  return t;
}

namespace {
std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
void replace_once(std::string& s, const std::string& marker, const std::string& with) {
  auto p = s.find(marker);
  if (p != std::string::npos) s.replace(p, marker.size(), with);
}
}  // namespace

std::string replay_html(const World& world, const Model& model, const Plan& plan, const ReplayOptions& options) {
  const Engine engine(world, model);
  ReplayTrace t = replay_trace(world, model, plan, options.checkpoint_budget);
  nlohmann::json j;
  j["title"] = options.title;
  j["source"] = options.source;
  j["width"] = world.width();
  j["height"] = world.height();
  j["layers"] = world.layers();
  j["dimensions"] = world.dimensions();
  std::string cells(static_cast<std::size_t>(world.grid_size()), '#');
  for (std::int32_t i = 0; i < world.grid_size(); ++i)
    if (world.is_free(i))
      cells[static_cast<std::size_t>(i)] = world.is_target(i) ? 'T' : world.is_exit(i) ? 'E' : world.is_sensitive(i) ? 'X' : '.';
  j["cells"] = std::move(cells);
  j["start"] = world.particles();
  j["plan"] = to_string(plan);
  j["move"] = std::string(to_string(engine.model().move));
  j["particles"] = std::string(to_string(engine.model().size));
  j["sticky"] = engine.sticky();
  j["exits"] = !world.exits().empty();
  j["sensitive"] = !world.sensitive_cells().empty();
  nlohmann::json tr;
  tr["unique"] = t.unique;
  tr["hash"] = t.hash;
  tr["delivered"] = t.delivered;
  tr["lost"] = t.lost;
  tr["sensitive_steps"] = t.sensitive_steps;
  tr["checkpoint_steps"] = t.checkpoint_steps;
  tr["checkpoint_cells"] = t.checkpoint_cells;
  tr["collected"] = t.collected;
  j["trace"] = std::move(tr);
  std::string data = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  // Inside <script>, "</script" or "<!--" could end or confuse the element: '<', '>' and
  // '&' only occur inside JSON strings, where \u003c etc. mean the same characters.
  std::string safe;
  safe.reserve(data.size());
  for (char c : data) {
    if (c == '<') safe += "\\u003c";
    else if (c == '>') safe += "\\u003e";
    else if (c == '&') safe += "\\u0026";
    else safe += c;
  }
  std::string page = detail::replay_template;
  replace_once(page, "<!--TILT_TITLE-->", html_escape(options.title));
  replace_once(page, "/*TILT_DATA*/", safe);
  return page;
}

void write_replay(const std::string& path, const World& world, const Model& model, const Plan& plan,
                  const ReplayOptions& options) {
  std::string page = replay_html(world, model, plan, options);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, 0, 0, "cannot write the replay page");
  out << page;
  out.close();
  if (!out) throw InputError(path, 0, 0, "cannot write the replay page");
}

}  // namespace tilt::render
