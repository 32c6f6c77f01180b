#include "tilt/io/format_loss.hpp"

namespace tilt::io {

std::vector<std::string> format_losses(const World& w, Format format) {
  std::vector<std::string> lost;
  auto cells = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + " cell" + (n == 1 ? "" : "s");
  };
  // .tilt marks no particle on an exit or sensitive cell (one on an exit is lost anyway).
  std::size_t unmarkable = 0;
  for (auto p : w.particles()) unmarkable += (w.is_exit(p) || w.is_sensitive(p)) ? 1 : 0;
  if (format == Format::Tilt) {
    if (unmarkable && w.particles() != w.default_particles())
      lost.push_back(std::to_string(unmarkable) + " particle" + (unmarkable == 1 ? "" : "s") +
                     " on exit or sensitive cells (.tilt cannot mark them)");
    return lost;
  }
  // No other format has exit or sensitive cells (the synchro automaton has no lost state;
  // sensitive cells are only a goal constraint, which it never held).
  if (!w.exits().empty()) lost.push_back("the " + cells(w.exits().size(), "exit"));
  if (format == Format::Synchro) return lost;
  if (!w.sensitive_cells().empty()) lost.push_back("the " + cells(w.sensitive_cells().size(), "sensitive"));
  // Several layers: the writers refuse such a world themselves, with their own message.
  if (w.dimensions() == 3 && w.layers() == 1) lost.push_back("the third dimension ('; dimensions 3')");
  // Map and image formats read back with every free cell full and no targets (PGM keeps
  // target cells as grey, but no particles).
  const bool keeps_targets = format == Format::Pgm;
  if (!w.targets().empty() && !keeps_targets)
    lost.push_back("the " + std::to_string(w.targets().size()) + " target cell" + (w.targets().size() == 1 ? "" : "s"));
  const std::size_t particles = w.particles().size();
  const auto free = static_cast<std::size_t>(w.free_count());
  if (particles != free)
    lost.push_back(std::to_string(particles) + " particle" + (particles == 1 ? "" : "s") + " on " + std::to_string(free) +
                   " free cells (the format reads back as every free cell full)");
  if (w.designated()) lost.push_back("the designated particle ('; deliver')");
  for (const auto& [k, v] : w.metadata())
    if (k == "model") lost.push_back("the '; model " + v + "' line");
  return lost;
}

}  // namespace tilt::io
