// `tiltlab convert IN OUT [--format F]`: between world formats (.tilt, .map, .pbm, .pgm;
// images in), and to the synchronizing-word solvers' DFA text (`--format synchro`, .aut).
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/format_loss.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::cli {
namespace {

struct ConvertOptions {
  std::string in, out, format, move = "discrete";
  double cell_size = 0;  // WKT input: rasterisation cell size (tilt/geometry/wkt.hpp)
  WorldOptions world;
  bool json = false;
  bool lossy = false;
};

int convert(const ConvertOptions& o) {
  std::optional<io::Format> f;
  if (!o.format.empty()) f = io::parse_format(o.format);
  if (!f) f = io::format_from_extension(o.out);
  if (!f) throw InputError(o.out, 0, 0, "cannot tell the output format from the name; give --format tilt|map|pbm|pgm|synchro");
  WorldOptions wo = o.world;
  const bool wkt = o.in.size() > 4 && o.in.compare(o.in.size() - 4, 4, ".wkt") == 0;
  if (o.cell_size > 0) wo.cell_size = o.cell_size;
  if (wkt && !(wo.cell_size > 0)) throw InputError("--cell-size", 0, 0, "WKT input needs --cell-size S (S > 0)");
  const World w = load_world(o.in, wo);
  // The writer's own refusals (e.g. a 3D world as .map) come first, then what it would drop.
  const MoveKind move = o.move == "maximal" ? MoveKind::Maximal : MoveKind::Discrete;
  if (*f != io::Format::Synchro) (void)io::format_world(w, *f, move, o.out);
  const auto lost = io::format_losses(w, *f);
  if (!lost.empty() && !o.lossy) {
    std::string what;
    for (const auto& l : lost) what += (what.empty() ? "" : "; ") + l;
    throw InputError(o.out, 0, 0, std::string(io::to_string(*f)) + " cannot hold " + what + " (--lossy writes it anyway)");
  }
  io::write_world(w, o.out, f, move);
  if (o.json) {
    nlohmann::json j;
    j["input"] = o.in;
    j["output"] = o.out;
    j["format"] = std::string(io::to_string(*f));
    j["width"] = w.width();
    j["height"] = w.height();
    j["layers"] = w.layers();
    j["free_cells"] = w.free_count();
    j["particles"] = w.particles().size();
    j["particle_count"] = w.particles().size();
    if (*f == io::Format::Synchro) j["model"] = o.move;
    nlohmann::json dropped = nlohmann::json::array();
    for (const auto& l : lost) dropped.push_back(l);
    j["dropped"] = std::move(dropped);
    print_json(j);
  } else {
    std::cout << "wrote " << o.out << " (" << io::to_string(*f) << ", " << w.width() << " x " << w.height()
              << (w.layers() > 1 ? " x " + std::to_string(w.layers()) : std::string()) << ", " << w.free_count()
              << " free cells)\n";
  }
  return exit_ok;
}

}  // namespace

void add_convert(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ConvertOptions>();
  auto* cmd = app.add_subcommand("convert", "Convert a world between formats (image -> .tilt/.map included; DFA text)");
  cmd->add_option("IN", o->in, "Input world (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("OUT", o->out, "Output file; format from --format or the extension (.tilt .map .pbm .pgm .aut)")
      ->required();
  cmd->add_option("--format", o->format, "Output format")
      ->check(CLI::IsMember({"tilt", "map", "pbm", "pgm", "synchro"}));
  cmd->add_option("--model", o->move, "synchro only: the DFA's move kind, discrete or maximal (small particles)")
      ->check(CLI::IsMember({"discrete", "maximal"}))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--cell-size", o->cell_size,
                  "WKT input (.wkt, POLYGON/MULTIPOLYGON): grid cell size; a cell is free when its square lies inside a polygon")
      ->check(real_in(0, std::numeric_limits<double>::max(), true));
  cmd->add_flag("--lossy", o->lossy, "Write even when the output format cannot hold the whole world (targets, particles, "
                                     "'; deliver', '; model', 3D); the JSON lists what was dropped");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return convert(*o); }; });
}

}  // namespace tilt::cli
