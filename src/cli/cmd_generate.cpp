// `tiltlab generate FAMILY --size N --seed S [-o FILE] [--json]`: one member of a seeded
// world family (src/tilt/generate/families.hpp), written as .tilt (or any format
// write_world knows, by extension) or printed on stdout. Same arguments, same world.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::cli {
namespace {

struct GenerateOptions {
  std::string family;
  int size = 10;
  std::uint64_t seed = 1;
  double loops = 0.1;
  double density = 0.2;
  std::string target;
  std::string output;
  bool json = false;
};

int run_generate(const GenerateOptions& o) {
  if (!generate::is_family(o.family)) {
    std::string names;
    for (const auto& n : generate::family_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("FAMILY", 0, 0, "unknown family '" + o.family + "' (expected one of " + names + ")");
  }
  generate::FamilyOptions f;
  f.loops = o.loops;
  f.density = o.density;
  if (!o.target.empty()) f.target = generate::parse_target_placement(o.target);
  World world = [&] {
    try {
      return generate::generate(o.family, o.size, o.seed, f);
    } catch (const std::invalid_argument& e) {
      throw InputError("--size", 0, 0, e.what());
    }
  }();
  if (!o.output.empty()) {
    // A name without a world extension would get .tilt text under a misleading name.
    if (!io::format_from_extension(o.output))
      throw InputError("-o", 0, 0, "cannot tell the format of '" + o.output +
                                       "' (use .tilt, .map, .pbm, .pgm or .aut; `tiltlab render` draws pictures)");
    io::write_world(world, o.output);
  }
  if (o.json) {
    nlohmann::json j;
    j["family"] = o.family;
    j["size"] = o.size;
    j["seed"] = o.seed;
    j["width"] = world.width();
    j["height"] = world.height();
    j["n"] = static_cast<std::int64_t>(world.width()) * world.height();  // the paper's n = width x height
    j["grid_cells"] = j["n"];
    j["free_cells"] = world.free_count();
    j["particles"] = world.particles().size();  // kept for scripts: the count, as `particle_count`
    j["particle_count"] = world.particles().size();
    j["targets"] = world.targets().size();
    if (o.output.empty()) j["tilt"] = io::format_tilt(world);
    else j["file"] = o.output;
    print_json(j);
  } else if (o.output.empty()) {
    std::cout << io::format_tilt(world);
  }
  return exit_ok;
}

}  // namespace

void add_generate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<GenerateOptions>();
  auto* cmd = app.add_subcommand("generate", "Generate a seeded world of a family (polyomino, maze, comb, spiral, rooms, "
                                             "vascular, filled_square, square)");
  cmd->add_option("family", o->family, "polyomino | maze | comb | spiral | rooms | vascular | filled_square | square")
      ->required();
  cmd->add_option("--size", o->size,
                  "The family's parameter: polyomino: free cells; maze: maze cells per side ((2*size-1)^2 grid); comb: "
                  "teeth; spiral, vascular, square: side of the bounding box (walls included; the world is cropped to "
                  "its free space); rooms: rooms per side; filled_square: side of the filled square, rounded up to odd, "
                  "plus the surrounding ring")
      ->check(integer_in(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed (same seed, same world)")->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))->capture_default_str();
  cmd->add_option("--loops", o->loops, "maze, rooms: probability that a spare wall or door is opened")
      ->check(real_in(0, 1))
      ->capture_default_str();
  cmd->add_option("--density", o->density, "square: obstacle density before keeping the largest component")
      ->check(real_in(0, 0.99))
      ->capture_default_str();
  cmd->add_option("--target", o->target, "Make one cell a target: none | centre | random | corner")
      ->check(CLI::IsMember({"none", "centre", "center", "random", "corner"}));
  cmd->add_option("-o,--output", o->output, "Write the world to FILE (format by extension, .tilt by default)");
  cmd->add_flag("--json", o->json, "Print a JSON summary (with the .tilt text when no -o is given)");
  cmd->callback([o, &run] { run = [o] { return run_generate(*o); }; });
}

}  // namespace tilt::cli
