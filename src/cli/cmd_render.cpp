// `tiltlab render WORLD [--plan SEQ|--plan-file F] [--frames every:K] -o FILE.svg|png|pdf`:
// draws the world (obstacles, free cells, targets, particles with their merged counts or
// as large discs) or a plan as a grid of frames, with optional highlighted cell sets.
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/frames.hpp"
#include "tilt/render/image_format.hpp"
#include "tilt/render/plan_file.hpp"
#include "tilt/render/world_picture.hpp"

namespace tilt::cli {
namespace {

struct RenderOptions {
  std::string path, output, plan, plan_file, frames = "auto", title;
  std::vector<std::string> highlights;
  WorldOptions world;
  ModelOptions model;
  double cell_size = 0;
  int columns = 0;
  bool no_counts = false, no_grid = false, json = false;
};

constexpr std::size_t max_frames = 400;
constexpr double validate_budget = 2e8;  // particle-steps replayed by the reference simulator

// "label=X,Y;X,Y" or "X,Y;X,Y".
render::CellSet parse_highlight(const World& w, const std::string& text, std::size_t index) {
  render::CellSet set;
  std::string cells = text;
  auto eq = text.find('=');
  if (eq != std::string::npos) {
    set.label = text.substr(0, eq);
    cells = text.substr(eq + 1);
  }
  if (set.label.empty()) set.label = "highlight " + std::to_string(index + 1);
  std::size_t start = 0;
  while (start <= cells.size()) {
    auto end = cells.find(';', start);
    std::string item = cells.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!item.empty()) {
      // Highlights may mark obstacles too (e.g. gadget walls): parse the coordinates here.
      int c[3] = {0, 0, 0}, k = 0;
      std::size_t p = 0;
      bool ok = true;
      while (ok && p <= item.size() && k < 3) {
        auto q = item.find(',', p);
        std::string num = item.substr(p, q == std::string::npos ? std::string::npos : q - p);
        ok = !num.empty() && num.size() <= 6 && num.find_first_not_of("0123456789") == std::string::npos;
        if (ok) c[k++] = std::stoi(num);
        if (q == std::string::npos) break;
        p = q + 1;
        if (k == 3) ok = false;
      }
      const std::int32_t i = ok && k >= 2 && (k == 2 || w.layers() > 1 || c[2] == 0) ? w.index(c[0], c[1], c[2]) : no_cell;
      if (i == no_cell)
        throw InputError("--highlight", 0, 0, "'" + item + "' is not a cell X,Y (or X,Y,Z) inside the world");
      set.cells.push_back(i);
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (set.cells.empty()) throw InputError("--highlight", 0, 0, "no cells in '" + text + "'");
  return set;
}

int render_cmd(const RenderOptions& o) {
  render::format_from_path(o.output);  // reject an unknown extension before any work
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  render::PictureOptions pic;
  pic.cell_size = o.cell_size;
  pic.columns = o.columns;
  pic.counts = !o.no_counts;
  pic.grid_lines = !o.no_grid;
  pic.title = o.title;
  for (std::size_t k = 0; k < o.highlights.size(); ++k) pic.highlights.push_back(parse_highlight(w, o.highlights[k], k));

  const bool has_plan = !o.plan.empty() || !o.plan_file.empty();
  Plan plan;
  if (!o.plan_file.empty()) plan = render::read_plan_file(o.plan_file, w.dimensions());
  else if (!o.plan.empty()) plan = parse_plan(o.plan, w.dimensions(), "--plan");

  const Engine engine(w, model);
  std::size_t frame_count = 1;
  std::optional<checkers::Validation> validation;
  std::size_t unique_final = 0;
  if (!has_plan) {
    render::draw_world(o.output, w, model, pic);
    unique_final = engine.start().count();
  } else {
    const auto steps = render::frame_steps(plan.size(), parse_frames_every(o.frames, plan.size()));
    if (steps.size() > max_frames)
      throw InputError("--frames", 0, 0,
                       std::to_string(steps.size()) + " frames is too many (at most " + std::to_string(max_frames) +
                           "): use a larger every:K");
    const auto frames = render::replay_frames(engine, plan, steps);
    render::draw_frames(o.output, w, model, frames, pic);
    frame_count = frames.size();
    unique_final = frames.back().unique();
    const double cost = static_cast<double>(w.particles().size()) * (model.large() ? static_cast<double>(w.particles().size()) : 1.0) *
                        static_cast<double>(std::max<std::size_t>(plan.size(), 1)) *
                        (model.maximal() ? std::max({w.width(), w.height(), w.layers()}) : 1);
    if (cost <= validate_budget) validation = checkers::validate(w, model, plan, Goal{});
  }
  const auto size = has_plan ? render::frames_picture_size(w, model, frame_count, pic)
                             : render::world_picture_size(w, model, pic);
  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["output"] = o.output;
    j["format"] = std::string(render::to_string(render::format_from_path(o.output)));
    j["width"] = size.first;
    j["height"] = size.second;
    j["cell_size"] = render::effective_cell_size(w, frame_count, pic);
    j["frames"] = frame_count;
    // `verified`: the plan drawn was replayed by the independent validator (`collected`
    // says whether it meets the goal); null without a plan.
    plan_json(j, has_plan ? std::optional<Plan>(plan) : std::nullopt, validation ? std::optional<bool>(true) : std::nullopt);
    j["plan_length"] = plan.size();  // kept for scripts; `length` is null without a plan
    j["unique"] = unique_final;
    if (validation) j["collected"] = validation->ok;
    model_json(j, model, engine.sticky());
    j["particle_count"] = w.particles().size();
    print_json(j);
  } else {
    std::cout << "wrote " << o.output << " (" << static_cast<long>(size.first) << " x " << static_cast<long>(size.second)
              << ", " << frame_count << (frame_count == 1 ? " frame" : " frames") << ")\n";
    if (validation)
      std::cout << "collected: " << (validation->ok ? "yes" : "no") << " (checked by the reference simulator)\n";
  }
  return exit_ok;
}

}  // namespace

void add_render(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "Draw a world, or a plan as a grid of frames (SVG, PNG or PDF by extension)");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("-o,--output", o->output, "Picture to write: FILE.svg, FILE.png or FILE.pdf")->required();
  auto* p = cmd->add_option("--plan", o->plan, "Commands to replay, e.g. ulldr");
  cmd->add_option("--plan-file", o->plan_file, "File with the commands (whitespace and ';' comment lines allowed)")
      ->excludes(p);
  cmd->add_option("--frames", o->frames,
                  "Which steps to draw: every:K (start, every K-th step, end), all, ends, auto (about 8 frames)")
      ->capture_default_str();
  cmd->add_option("--highlight", o->highlights,
                  "Cells to highlight as LABEL=X,Y;X,Y;... (repeat for several labelled sets)");
  cmd->add_option("--cell-size", o->cell_size, "Units (pixels/points) per cell; 0 = fit about 1400 units")
      ->check(real_in(0, 200))
      ->capture_default_str();
  cmd->add_option("--columns", o->columns, "Frames per row (0 = choose)")->check(integer_in(0, 400));
  cmd->add_option("--title", o->title, "Title above the picture");
  cmd->add_flag("--no-counts", o->no_counts, "Do not print merged-particle counts in the cells");
  cmd->add_flag("--no-grid", o->no_grid, "Do not draw grid lines");
  add_model_options(cmd, o->model);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return render_cmd(*o); }; });
}

}  // namespace tilt::cli
