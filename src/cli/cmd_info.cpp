// `tiltlab info WORLD [--json]`: size, dimension, free/obstacle cells, components of free
// space, particles, targets and the exact diameter of the free space (iFUB, see
// tilt/io/world_summary.hpp). The answer is built as one JSON object; text output prints
// its fields in `display_order` and then any other field, so adding a field is one line.
// Its limits (--max-bfs-visits, and --max-seconds from the start of the command, loading
// included) bound the diameter's searches; --max-memory-mb refuses a world whose tables
// would not fit; the rest is linear in the grid, so the default
// visit cap finishes on every world the readers accept (then the diameter may be an interval).
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/geometry/world_info.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt::cli {
namespace {

struct InfoOptions {
  std::string path;
  WorldOptions world;
  bool json = false;
  std::int64_t max_bfs_visits = geometry::default_info_bfs_visits;  // a few seconds; open grids of millions of cells need far more
  double max_seconds = 0;  // none: the visit cap alone bounds the work (and keeps the answer load-independent)
  std::uint64_t max_memory_mb = 0;  // none: the readers' grid cap bounds the world, the summary is linear in it
};

// Text output prints these first, in this order.
const std::vector<std::string> display_order = {
    "world",      "dimensions",    "width",          "height",         "layers",     "free_cells",
    "obstacle_cells", "components", "holes", "largest_component", "particles", "targets", "exits", "sensitive_cells", "diameter",
    "diameter_exact", "diameter_upper", "stop_reason", "designated", "metadata"};

std::string text_value(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "none";
  if (v.is_array() && !v.empty() && v.front().is_number()) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ",") + e.dump();
    return s;
  }
  return v.dump();
}

void print_text(const nlohmann::json& j) {
  for (const auto& k : display_order)
    if (j.contains(k)) std::cout << k << ": " << text_value(j.at(k)) << "\n";
  for (const auto& [k, v] : j.items())
    if (std::find(display_order.begin(), display_order.end(), k) == display_order.end())
      std::cout << k << ": " << text_value(v) << "\n";
}

}  // namespace

void add_info(CLI::App& app, Runner& run) {
  auto o = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand("info", "Describe a world: size, free space, components, particles, diameter");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--max-bfs-visits", o->max_bfs_visits,
                  "Work limit for the exact diameter, in visited cells (0 = none); when hit, bounds are reported")
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--max-seconds", o->max_seconds,
                  "Time limit from the start, loading included, for the diameter's searches (0 = none); when hit, "
                  "bounds are reported")
      ->capture_default_str()
      ->check(real_in(0, max_seconds_accepted));
  cmd->add_option("--max-memory-mb", o->max_memory_mb,
                  "Memory limit for the world and the summary's tables (MiB, 0 = none); a larger world is refused "
                  "before it is built")
      ->capture_default_str()
      ->check(integer_in(0, max_memory_mb_option));
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] {
    run = [o] {
      Limits limits;
      limits.max_seconds = o->max_seconds;
      limits.max_memory_mb = o->max_memory_mb;
      const Budget budget = command_budget(limits);
      const Budget::Scope scope(budget);
      const World w = load_world(o->path, o->world);
      const std::uint64_t need = w.memory_bytes() + io::summary_bytes(w), mb = o->max_memory_mb;
      if (mb && need > (mb << 20))
        throw LimitReached(StopReason::Memory, o->path + ": the world and the summary's tables take " +
                                                   std::to_string((need + (1 << 20) - 1) >> 20) +
                                                   " MiB, more than the memory limit of " + std::to_string(mb) + " MiB");
      nlohmann::json j = geometry::info_json(w, o->max_bfs_visits);
      j["world"] = o->path;
      if (o->json) {
        print_json(j);
      } else {
        print_text(j);
      }
      return exit_ok;
    };
  });
}

}  // namespace tilt::cli
