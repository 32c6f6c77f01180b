// The `_tiltlab` extension module: errors, the motion model, JSON conversion and the
// polling loop shared by every search; worlds in world.cpp, the questions in questions.cpp.
#include <new>
#include <stdexcept>

#include <pybind11/operators.h>

#include "binding.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/model_choice.hpp"

namespace tilt::python {

const io::WorldSummary& PyWorld::summarize() const {
  if (!summary) summary = io::summarize(world);
  return *summary;
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(to_python(e));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    default: throw std::runtime_error("unexpected JSON value of type " + std::string(j.type_name()));
  }
}

std::int32_t cell_index(const World& w, const py::object& cell, const std::string& what) {
  std::vector<long> v;
  try {
    for (const auto& item : cell) v.push_back(item.cast<long>());
  } catch (const py::cast_error&) {
    v.clear();
  }
  const bool three = w.dimensions() == 3;
  if (!(v.size() == 2 || (v.size() == 3 && (three || v[2] == 0))))
    throw InputError(what, 0, 0, std::string("expected a cell (x, y") + (three ? ", z)" : ")"));
  const long z = v.size() == 3 ? v[2] : 0;
  if (v[0] < 0 || v[1] < 0 || z < 0 || v[0] >= w.width() || v[1] >= w.height() || z >= w.layers())
    throw InputError(what, 0, 0, "cell (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) +
                                     (v.size() == 3 ? ", " + std::to_string(z) : std::string()) + ") is outside the grid");
  const auto i = w.index(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(z));
  if (!w.is_free(i)) throw InputError(what, 0, 0, "cell (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ") is an obstacle");
  return i;
}

bool Poller::poll(double seconds) {
  if (PyErr_CheckSignals() != 0) {
    error_.emplace();  // fetches KeyboardInterrupt (or what a signal handler raised)
    return false;
  }
  if (progress_.is_none()) return true;
  try {
    const py::object r = progress_(seconds);
    return r.is_none() || r.cast<bool>();
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
    return false;
  }
}

}  // namespace tilt::python

PYBIND11_MODULE(_tiltlab, m) {
  namespace py = pybind11;
  using namespace tilt;
  m.doc() = "tiltlab's C++ library (import the `tiltlab` package, not this module)";

  // tiltlab.InputError: a ValueError with file, line, column and message.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::handle(input_error)(py::str(e.located()));
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("column") = e.col();
      err.attr("message") = std::string(e.what());
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "out of memory (lower the limits, e.g. max_memory_mb)");
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (cast errors, ...) keep their types
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::exception& e) {
      // Anything else from the library is a bug, as exit 2 is on the command line.
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    }
  });

  m.def(
      "choose_model",
      [](const python::PyWorld& w, const std::optional<std::string>& move, const std::optional<std::string>& particles,
         std::optional<bool> sticky) {
        ModelChoice c;
        if (move) {
          c.move = parse_move_kind(*move);
          if (!c.move) throw InputError("model", 0, 0, "unknown move kind '" + *move + "' (expected discrete or maximal)");
        }
        if (particles) {
          c.size = parse_particle_size(*particles);
          if (!c.size) throw InputError("particles", 0, 0, "unknown particle size '" + *particles + "' (expected small or large)");
        }
        c.sticky = sticky;
        return choose_model(w.world, c);
      },
      py::arg("world"), py::arg("move"), py::arg("particles"), py::arg("sticky"),
      "The model of a call on `world`: each part given wins, else the world's '; model' line, else discrete small "
      "(tilt::choose_model, as the program's --model/--particles/--no-sticky)");

  py::class_<Model>(m, "Model", "A motion model: move kind, particle size, sticky targets")
      .def(py::init([](const std::string& move, const std::string& particles, std::optional<bool> sticky) {
             Model model;
             const auto mk = parse_move_kind(move);
             if (!mk) throw InputError("model", 0, 0, "unknown move kind '" + move + "' (expected discrete or maximal)");
             const auto ps = parse_particle_size(particles);
             if (!ps) throw InputError("particles", 0, 0, "unknown particle size '" + particles + "' (expected small or large)");
             model.move = *mk;
             model.size = *ps;
             // As on the command line: large particles use sticky targets unless told not to.
             model.sticky = sticky.value_or(model.size == ParticleSize::Large);
             return model;
           }),
           py::arg("move") = "discrete", py::arg("particles") = "small", py::arg("sticky") = py::none(),
           "Model(move='discrete'|'maximal', particles='small'|'large', sticky=None). sticky=None means: "
           "sticky targets for large particles (the program's default, --no-sticky turns it off).")
      .def_property_readonly("move", [](const Model& x) { return std::string(to_string(x.move)); },
                             "'discrete' or 'maximal'")
      .def_property_readonly("particles", [](const Model& x) { return std::string(to_string(x.size)); },
                             "'small' or 'large'")
      .def_property_readonly("sticky", [](const Model& x) { return x.sticky; },
                             "whether target cells absorb large particles (ignored for small ones)")
      .def(py::self == py::self)
      .def("__hash__", [](const Model& x) { return static_cast<int>(x.move) * 4 + static_cast<int>(x.size) * 2 + x.sticky; })
      .def("__repr__", [](const Model& x) {
        return "Model('" + std::string(to_string(x.move)) + "', '" + std::string(to_string(x.size)) + "', sticky=" +
               (x.sticky ? "True" : "False") + ")";
      });

  tilt::python::bind_world(m);
  tilt::python::bind_questions(m);
}
