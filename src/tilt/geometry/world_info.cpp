// info_json (world_info.hpp).
#include "tilt/geometry/world_info.hpp"

#include "tilt/core/outcome_json.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt::geometry {

nlohmann::json info_json(const World& w, std::int64_t max_bfs_visits) {
  const io::WorldSummary s = io::summarize(w, max_bfs_visits);
  nlohmann::json j;
  j["dimensions"] = w.dimensions();
  j["width"] = w.width();
  j["height"] = w.height();
  j["layers"] = w.layers();
  j["free_cells"] = w.free_count();
  j["obstacle_cells"] = static_cast<std::int64_t>(w.grid_size()) - w.free_count();
  j["components"] = s.components;
  j["largest_component"] = s.largest_component;
  // Holes of the free space by the summary's linear count (the CGAL polygons give the same
  // number, tests/geometry, but cost far more on big worlds); none for 3D worlds.
  j["holes"] = s.holes >= 0 ? nlohmann::json(s.holes) : nlohmann::json(nullptr);
  j["particles"] = w.particles().size();  // kept for scripts: the count, as `particle_count`
  j["particle_count"] = w.particles().size();
  j["targets"] = w.targets().size();
  j["exits"] = w.exits().size();
  j["sensitive_cells"] = w.sensitive_cells().size();
  j["diameter"] = s.diameter;
  j["diameter_exact"] = s.diameter_exact;
  j["diameter_upper"] = s.diameter_upper;
  j["stop_reason"] = std::string(to_string(s.stop_reason));  // why the diameter is an interval
  j["designated"] = w.designated() ? cell_json(w, *w.designated()) : nlohmann::json(nullptr);
  nlohmann::json meta = nlohmann::json::object();
  for (const auto& [k, v] : w.metadata()) meta[k] = v;
  j["metadata"] = meta;
  return j;
}

}  // namespace tilt::geometry
