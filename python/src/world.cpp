// Worlds in Python: reading (every format, with the image options), NumPy arrays both
// ways, writing every format, the facts `tiltlab info` reports, simulation with a
// per-step trace, and pictures as bytes.
#include <pybind11/numpy.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>

#include "binding.hpp"
#include "checkers/simulation.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/core/slip.hpp"
#include "tilt/geometry/world_info.hpp"
#include "tilt/geometry/wkt.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/render/frames.hpp"
#include "tilt/render/world_picture.hpp"

namespace tilt::python {
namespace {

using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;

// `tiltlab info`'s diameter work limit, so that info() gives the program's answer.
// As `render --frames`: more frames than this is an error.
constexpr std::size_t max_frames = 400;

std::vector<py::ssize_t> shape_of(const World& w) {
  if (w.dimensions() == 3) return {w.layers(), w.height(), w.width()};
  return {w.height(), w.width()};
}

py::tuple shape_tuple(const World& w) {
  const auto s = shape_of(w);
  py::tuple t(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) t[k] = s[k];
  return t;
}

// A bool array of the world's shape with `f(i)` for every grid index (the array is laid
// out z, y, x, which is the grid index order).
template <class F>
BoolArray grid_array(const World& w, F f) {
  BoolArray a(shape_of(w));
  bool* p = a.mutable_data();
  for (std::int32_t i = 0; i < w.grid_size(); ++i) p[i] = f(i);
  return a;
}

// The cells of a bool array of the world's shape (`what` names the argument in errors).
std::vector<std::int32_t> cells_of(const World& w, const BoolArray& a, const std::string& what) {
  const auto s = shape_of(w);
  bool same = a.ndim() == static_cast<py::ssize_t>(s.size());
  for (std::size_t k = 0; same && k < s.size(); ++k) same = a.shape(static_cast<py::ssize_t>(k)) == s[k];
  if (!same) throw InputError(what, 0, 0, "the array's shape differs from the world's");
  std::vector<std::int32_t> out;
  const bool* p = a.data();
  for (std::int32_t i = 0; i < w.grid_size(); ++i)
    if (p[i]) {
      if (!w.is_free(i)) {
        const Cell c = w.cell(i);
        throw InputError(what, 0, 0, "cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is an obstacle");
      }
      out.push_back(i);
    }
  return out;
}

py::list cell_list(const World& w, const std::vector<std::int32_t>& cells) {
  py::list out;
  for (auto i : cells) {
    const Cell c = w.cell(i);
    if (w.dimensions() == 3) out.append(py::make_tuple(c.x, c.y, c.z));
    else out.append(py::make_tuple(c.x, c.y));
  }
  return out;
}

// Cells given as a bool array of the world's shape or as a list of (x, y[, z]).
std::vector<std::int32_t> cells_from(const World& w, const py::object& cells, const std::string& what) {
  if (py::isinstance<py::array>(cells)) return cells_of(w, cells.cast<BoolArray>(), what);
  std::vector<std::int32_t> out;
  for (const auto& c : cells) out.push_back(cell_index(w, py::reinterpret_borrow<py::object>(c), what));
  return out;
}

io::ReadOptions read_options(double threshold, bool largest_component, const std::string& swamp_water,
                             const std::optional<std::vector<int>>& crop, const std::optional<std::vector<int>>& resize,
                             const std::string& resample, const std::optional<std::string>& format) {
  io::ReadOptions r;
  if (!(threshold >= 0 && threshold < 1)) throw InputError("threshold", 0, 0, "expected 0 <= threshold < 1");
  r.threshold = threshold;
  r.largest_component = largest_component;
  if (swamp_water != "free" && swamp_water != "blocked")
    throw InputError("swamp_water", 0, 0, "expected 'free' or 'blocked', got '" + swamp_water + "'");
  r.swamp_water_blocked = swamp_water == "blocked";
  if (resample != "nearest" && resample != "average")
    throw InputError("resample", 0, 0, "expected 'nearest' or 'average', got '" + resample + "'");
  r.resample = resample == "average" ? io::Resample::Average : io::Resample::Nearest;
  if (crop) {
    const auto& v = *crop;
    if (v.size() != 4 || v[0] < 0 || v[1] < 0 || v[2] <= 0 || v[3] <= 0)
      throw InputError("crop", 0, 0, "expected (x, y, width, height) with x, y >= 0 and width, height > 0");
    r.crop_x = v[0], r.crop_y = v[1], r.crop_width = v[2], r.crop_height = v[3];
  }
  if (resize) {
    if (resize->size() != 2 || (*resize)[0] <= 0 || (*resize)[1] <= 0)
      throw InputError("resize", 0, 0, "expected (width, height) with positive integers");
    r.resize_width = (*resize)[0], r.resize_height = (*resize)[1];
  }
  if (format) {
    r.format = io::parse_format(*format);
    if (!r.format || *r.format == io::Format::Synchro)
      throw InputError("format", 0, 0, "unknown input format '" + *format + "' (expected tilt, map, pbm, pgm or png)");
  }
  return r;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

PyWorld load(const std::string& path, double threshold, bool largest_component, const std::string& swamp_water,
             const std::optional<std::vector<int>>& crop, const std::optional<std::vector<int>>& resize,
             const std::string& resample, const std::optional<std::string>& format, std::optional<double> cell_size) {
  const auto r = read_options(threshold, largest_component, swamp_water, crop, resize, resample, format);
  if (ends_with(path, ".wkt")) {
    if (!cell_size || !(*cell_size > 0)) throw InputError("cell_size", 0, 0, "WKT input needs cell_size > 0");
    return {geometry::read_wkt_world(path, *cell_size), path, {}};
  }
  if (cell_size) throw InputError("cell_size", 0, 0, "cell_size applies to WKT files (.wkt)");
  return {io::read_world(path, r), path, {}};
}

World from_array(const BoolArray& free, const std::optional<BoolArray>& particles, const std::optional<BoolArray>& targets) {
  if (free.ndim() != 2 && free.ndim() != 3) throw InputError("free", 0, 0, "expected a 2D (rows, columns) or 3D (layers, rows, columns) array");
  const bool three = free.ndim() == 3;
  const auto layers = three ? free.shape(0) : 1;
  const auto height = free.shape(three ? 1 : 0);
  const auto width = free.shape(three ? 2 : 1);
  if (width < 1 || height < 1 || layers < 1) throw InputError("free", 0, 0, "the array is empty");
  if (static_cast<std::int64_t>(width) * height * layers > max_grid_cells)
    throw InputError("free", 0, 0, "the grid has more than " + std::to_string(max_grid_cells) + " cells");
  std::vector<CellKind> kinds(static_cast<std::size_t>(width * height * layers));
  const bool* p = free.data();
  for (std::size_t i = 0; i < kinds.size(); ++i) kinds[i] = p[i] ? CellKind::Free : CellKind::Obstacle;
  // A first world (without targets) gives the checks of cells_of for the other arrays.
  World grid(static_cast<int>(width), static_cast<int>(height), static_cast<int>(layers), kinds, {});
  if (three) grid.set_dimensions(3);
  if (targets)
    for (auto i : cells_of(grid, *targets, "targets")) kinds[static_cast<std::size_t>(i)] = CellKind::Target;
  if (!particles) {
    World w(grid.width(), grid.height(), grid.layers(), std::move(kinds));
    if (three) w.set_dimensions(3);
    return w;
  }
  World w(grid.width(), grid.height(), grid.layers(), std::move(kinds), cells_of(grid, *particles, "particles"));
  if (three) w.set_dimensions(3);
  return w;
}

io::Format output_format(const std::string& name) {
  const auto f = io::parse_format(name);
  if (!f) throw InputError("format", 0, 0, "unknown format '" + name + "' (expected tilt, map, pbm, pgm or synchro)");
  return *f;
}

MoveKind move_kind(const std::string& name) {
  const auto k = parse_move_kind(name);
  if (!k) throw InputError("model", 0, 0, "unknown move kind '" + name + "' (expected discrete or maximal)");
  return *k;
}

// `tiltlab info --json`'s object: geometry::info_json, the program's own call.
nlohmann::json info_json(const PyWorld& pw) {
  nlohmann::json j = geometry::info_json(pw.world);
  j["world"] = pw.name;
  return j;
}

bool same_world(const World& a, const World& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.layers() != b.layers() ||
      a.dimensions() != b.dimensions() || a.particles() != b.particles() || a.designated() != b.designated())
    return false;
  for (std::int32_t i = 0; i < a.grid_size(); ++i)
    if (a.kind(i) != b.kind(i)) return false;
  return true;
}

// The simulate command's JSON plus the trace: per-step unique counts, or per-step
// occupancy (how many initial particles are in each cell), and the final occupancy.
py::tuple simulate(const PyWorld& pw, const std::string& moves, const Model& model, const std::optional<std::string>& trace,
                   bool check, std::optional<double> slip, std::uint64_t trials, std::uint64_t seed) {
  const World& w = pw.world;
  if (trace && *trace != "unique" && *trace != "occupancy")
    throw InputError("trace", 0, 0, "expected 'unique', 'occupancy' or None, got '" + *trace + "'");
  const Plan plan = parse_plan(moves, w.dimensions(), "plan");
  // The program's own call (checkers::simulate); `check` replays with the reference simulator.
  const auto s = checkers::simulate(w, model, plan, check ? checkers::CrossCheck::Always : checkers::CrossCheck::Never);
  nlohmann::json j = checkers::to_json(s, w);
  j["world"] = pw.name;
  // simulate --slip P --trials N --seed S: the program's estimate and its JSON.
  if (slip) {
    if (!(*slip >= 0 && *slip <= 1)) throw InputError("slip", 0, 0, "expected a probability from 0 to 1");
    if (trials < 1 || trials > 100000000) throw InputError("trials", 0, 0, "expected an integer from 1 to 100000000");
    j["slip"] = slip_json(slip_trials(w, model, plan, *slip, trials, seed));
  }
  const Engine engine(w, model);
  Bitset config(static_cast<std::size_t>(w.grid_size()));
  for (auto i : s.final_cells) config.set(static_cast<std::size_t>(i));

  py::object traced = py::none();
  if (trace && *trace == "unique") {
    traced = py::cast(render::unique_counts(engine, plan));
  } else if (trace) {
    std::vector<py::ssize_t> shape = shape_of(w);
    shape.insert(shape.begin(), static_cast<py::ssize_t>(plan.size() + 1));
    py::array_t<std::int32_t> a(shape);
    std::int32_t* p = a.mutable_data();
    std::fill(p, p + a.size(), 0);
    render::Replayer replay(engine);
    const auto n = static_cast<std::size_t>(w.grid_size());
    for (std::size_t k = 0; k <= plan.size(); ++k) {
      if (k > 0) replay.step(plan[k - 1]);
      for (const auto& [cell, count] : replay.frame().occupied) p[k * n + static_cast<std::size_t>(cell)] = count;
    }
    traced = std::move(a);
  }
  return py::make_tuple(to_python(j), traced, grid_array(w, [&](std::int32_t i) { return config.test(static_cast<std::size_t>(i)); }));
}

// `render --frames` values: every:K, all, ends, auto (about eight frames).
std::size_t frames_every(const std::string& s, std::size_t plan_length) {
  if (s == "auto") return plan_length <= 8 ? 1 : plan_length / 8 + (plan_length % 8 != 0);
  if (s == "all") return 1;
  if (s == "ends") return 0;
  if (s.rfind("every:", 0) == 0) {
    const std::string k = s.substr(6);
    if (!k.empty() && k.size() <= 9 && k.find_first_not_of("0123456789") == std::string::npos && std::stoul(k) > 0)
      return std::stoul(k);
  }
  throw InputError("frames", 0, 0, "expected 'every:K' (K >= 1), 'all', 'ends' or 'auto', got '" + s + "'");
}

// The picture as bytes: drawn into a private temporary file (the drawing library writes
// files; cairo's PNG and SVG writers need a path).
py::bytes render(const PyWorld& pw, const std::optional<std::string>& moves, const std::string& frames,
                 const std::string& format, const Model& model, double cell_size, int columns, const std::string& title,
                 bool counts, bool grid, const std::vector<std::pair<std::string, py::object>>& highlights) {
  const World& w = pw.world;
  if (format != "png" && format != "svg" && format != "pdf")
    throw InputError("format", 0, 0, "expected 'png', 'svg' or 'pdf', got '" + format + "'");
  if (!(cell_size >= 0 && cell_size <= 200)) throw InputError("cell_size", 0, 0, "expected 0 <= cell_size <= 200");
  render::PictureOptions pic;
  pic.cell_size = cell_size;
  pic.columns = columns;
  pic.counts = counts;
  pic.grid_lines = grid;
  pic.title = title;
  for (const auto& [label, cells] : highlights) pic.highlights.push_back({label, cells_from(w, cells, "highlights"), std::nullopt, false});
  std::optional<Plan> plan;
  if (moves) plan = parse_plan(*moves, w.dimensions(), "plan");
  std::string path = (std::getenv("TMPDIR") ? std::string(std::getenv("TMPDIR")) : std::string("/tmp")) + "/tiltlab-XXXXXX." + format;
  const int fd = mkstemps(path.data(), static_cast<int>(format.size() + 1));
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for the picture");
  close(fd);
  struct Remove {
    std::string p;
    ~Remove() { std::remove(p.c_str()); }
  } remove{path};
  {
    py::gil_scoped_release release;
    const Engine engine(w, model);
    if (!plan) {
      render::draw_world(path, w, model, pic);
    } else {
      const auto steps = render::frame_steps(plan->size(), frames_every(frames, plan->size()));
      if (steps.size() > max_frames)
        throw InputError("frames", 0, 0, std::to_string(steps.size()) + " frames is too many (at most " +
                                             std::to_string(max_frames) + "): use a larger every:K");
      render::draw_frames(path, w, model, render::replay_frames(engine, *plan, steps), pic);
    }
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return py::bytes(bytes);
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<PyWorld>(m, "World", "A grid world: free and obstacle cells, targets, particles (immutable)")
      .def_static("from_array",
                  [](const BoolArray& free, const std::optional<BoolArray>& particles, const std::optional<BoolArray>& targets) {
                    return PyWorld{from_array(free, particles, targets), "<array>", {}};
                  },
                  py::arg("free"), py::arg("particles") = py::none(), py::arg("targets") = py::none())
      .def("to_array",
           [](const PyWorld& pw, const std::string& what) {
             const World& w = pw.world;
             if (what == "free") return grid_array(w, [&](std::int32_t i) { return w.is_free(i); });
             if (what == "targets") return grid_array(w, [&](std::int32_t i) { return w.is_target(i); });
             if (what == "particles") {
               const Bitset init = w.initial();
               return grid_array(w, [&](std::int32_t i) { return init.test(static_cast<std::size_t>(i)); });
             }
             throw InputError("what", 0, 0, "expected 'free', 'particles' or 'targets', got '" + what + "'");
           },
           py::arg("what") = "free")
      .def("with_particles",
           [](const PyWorld& pw, const py::object& cells) {
             PyWorld out{pw.world, pw.name, {}};
             const auto d = pw.world.designated();
             auto particles = cells_from(pw.world, cells, "particles");
             const bool keep = d && std::find(particles.begin(), particles.end(), *d) != particles.end();
             out.world.set_designated(std::nullopt);  // it must stay a particle's cell
             out.world.set_particles(std::move(particles));
             if (keep) out.world.set_designated(d);
             return out;
           },
           py::arg("particles"))
      .def_property_readonly("name", [](const PyWorld& pw) { return pw.name; })
      .def_property_readonly("shape", [](const PyWorld& pw) { return shape_tuple(pw.world); })
      .def_property_readonly("width", [](const PyWorld& pw) { return pw.world.width(); })
      .def_property_readonly("height", [](const PyWorld& pw) { return pw.world.height(); })
      .def_property_readonly("layers", [](const PyWorld& pw) { return pw.world.layers(); })
      .def_property_readonly("dimensions", [](const PyWorld& pw) { return pw.world.dimensions(); })
      .def_property_readonly("free_cells", [](const PyWorld& pw) { return pw.world.free_count(); })
      .def_property_readonly("particles", [](const PyWorld& pw) { return pw.world.particles().size(); })
      .def_property_readonly("targets", [](const PyWorld& pw) { return pw.world.targets().size(); })
      .def_property_readonly("particle_cells", [](const PyWorld& pw) { return cell_list(pw.world, pw.world.particles()); })
      .def_property_readonly("target_cells", [](const PyWorld& pw) { return cell_list(pw.world, pw.world.targets()); })
      .def_property_readonly("designated",
                             [](const PyWorld& pw) -> py::object {
                               const auto d = pw.world.designated();
                               if (!d) return py::none();
                               return cell_list(pw.world, {*d})[0];
                             })
      .def_property_readonly("metadata",
                             [](const PyWorld& pw) {
                               py::dict d;
                               for (const auto& [k, v] : pw.world.metadata()) d[py::str(k)] = v;
                               return d;
                             })
      .def_property_readonly("components", [](const PyWorld& pw) { return pw.summarize().components; })
      .def_property_readonly("largest_component", [](const PyWorld& pw) { return pw.summarize().largest_component; })
      .def_property_readonly("diameter", [](const PyWorld& pw) { return pw.summarize().diameter; })
      .def("info", [](const PyWorld& pw) { return to_python(info_json(pw)); })
      .def("to_bytes",
           [](const PyWorld& pw, const std::string& format, const std::string& move) {
             return py::bytes(io::format_world(pw.world, output_format(format), move_kind(move), "format"));
           },
           py::arg("format") = "tilt", py::arg("move") = "discrete")
      .def("save",
           [](const PyWorld& pw, const std::filesystem::path& path, const std::optional<std::string>& format,
              const std::string& move) {
             io::write_world(pw.world, path.string(), format ? std::optional<io::Format>(output_format(*format)) : std::nullopt,
                             move_kind(move));
           },
           py::arg("path"), py::arg("format") = py::none(), py::arg("move") = "discrete")
      .def("__eq__", [](const PyWorld& a, const PyWorld& b) { return same_world(a.world, b.world); })
      .def("__repr__", [](const PyWorld& pw) {
        const World& w = pw.world;
        std::string size = std::to_string(w.width()) + "x" + std::to_string(w.height());
        if (w.dimensions() == 3) size += "x" + std::to_string(w.layers());
        return "<tiltlab.World " + pw.name + " " + size + ", " + std::to_string(w.free_count()) + " free cells, " +
               std::to_string(w.particles().size()) + " particles>";
      });

  m.def("load", &load, py::arg("path"), py::arg("threshold"), py::arg("largest_component"), py::arg("swamp_water"),
        py::arg("crop"), py::arg("resize"), py::arg("resample"), py::arg("format"), py::arg("cell_size"));
  m.def("from_text",
        [](const py::bytes& bytes, const std::string& name, double threshold, bool largest_component,
           const std::string& swamp_water, const std::optional<std::vector<int>>& crop,
           const std::optional<std::vector<int>>& resize, const std::string& resample, const std::optional<std::string>& format) {
          const auto r = read_options(threshold, largest_component, swamp_water, crop, resize, resample, format);
          return PyWorld{io::parse_world(std::string(bytes), name, r), name, {}};
        },
        py::arg("data"), py::arg("name"), py::arg("threshold"), py::arg("largest_component"), py::arg("swamp_water"),
        py::arg("crop"), py::arg("resize"), py::arg("resample"), py::arg("format"));
  m.def("simulate", &simulate, py::arg("world"), py::arg("plan"), py::arg("model"), py::arg("trace"), py::arg("check"),
        py::arg("slip"), py::arg("trials"), py::arg("seed"));
  m.def("render", &render, py::arg("world"), py::arg("plan"), py::arg("frames"), py::arg("format"), py::arg("model"),
        py::arg("cell_size"), py::arg("columns"), py::arg("title"), py::arg("counts"), py::arg("grid"),
        py::arg("highlights"));
}

}  // namespace tilt::python
