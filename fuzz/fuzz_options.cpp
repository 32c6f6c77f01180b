// Fuzzes the command-line option values that reach a parser. The first byte picks one:
//   0 cell strings "X,Y[,Z]" (parse_cell on a 2D and a 3D world),
//   1 `reduce --assignment` strings (parse_assignment, V = 1..16 from the second byte),
//   2 plan files / --moves (parse_plan in 2D and 3D),
//   3 image options --crop "X,Y,W,H", --resize "WxH", --resample, --input-format, --threshold
//     (load_world on a fixed small PGM, the rest of the input split at newlines),
//   4 whole option lists through CLI11 (model, limit and world options; CLI::ParseError is
//     the command line's own accepted failure, as in main),
//   5 `render --frames` values (parse_frames_every; plan length 997 * the second byte).
// Each must return or throw tilt::InputError (CLI::ParseError for 4); anything else is a finding.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "cli/common.hpp"
#include "fuzz_common.hpp"
#include "reductions/cnf.hpp"
#include "tilt/core/direction.hpp"

namespace {

tilt::World make_world(int layers) {
  std::vector<tilt::CellKind> k(static_cast<std::size_t>(5 * 4 * layers), tilt::CellKind::Free);
  k[6] = tilt::CellKind::Obstacle;
  tilt::World w(5, 4, layers, k);
  if (layers == 1) w.set_dimensions(2);
  return w;
}

const std::string& image_path() {
  static const std::string path = [] {
    std::string p = "/tmp/tilt_fuzz_options_" + std::to_string(getpid()) + ".pgm";
    std::ofstream out(p, std::ios::binary);
    out << "P2\n6 5\n255\n";
    for (int i = 0; i < 30; ++i) out << ((i % 7 == 3) ? 0 : 255) << ' ';
    out << '\n';
    return p;
  }();
  return path;
}

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const auto e = s.find(sep, pos);
    out.emplace_back(s.substr(pos, e == std::string_view::npos ? std::string_view::npos : e - pos));
    if (e == std::string_view::npos) break;
    pos = e + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  if (size < 2) return 0;
  static const World w2 = make_world(1), w3 = make_world(2);
  const std::string text(fuzz::as_text(data + 2, size - 2));
  switch (data[0] % 6) {
    case 0:
      for (const World* w : {&w2, &w3}) {
        std::int32_t i = -1;
        if (fuzz::accepts([&] { i = cli::parse_cell(*w, text, "--cell"); }))
          fuzz::check(i >= 0 && i < w->grid_size() && w->is_free(i), "parse_cell accepted a non-free cell");
      }
      break;
    case 1: {
      const int v = 1 + data[1] % 16;
      reductions::Assignment a;
      if (fuzz::accepts([&] { a = reductions::parse_assignment(text, v); })) {
        fuzz::check(a.size() == static_cast<std::size_t>(v) + 1, "assignment of the wrong size");
        reductions::Assignment again;
        fuzz::check(fuzz::accepts([&] { again = reductions::parse_assignment(reductions::to_string(a), v); }),
                    "to_string(assignment) is not readable");
        fuzz::check(again == a, "assignment round trip differs");
      }
      break;
    }
    case 2:
      for (int d : {2, 3}) {
        Plan p;
        if (fuzz::accepts([&] { p = parse_plan(text, d, "plan.txt"); })) {
          Plan again;
          fuzz::check(fuzz::accepts([&] { again = parse_plan(to_string(p), d); }), "to_string(plan) is not readable");
          fuzz::check(again == p, "plan round trip differs");
        }
      }
      break;
    case 3: {
      const auto parts = split(text, '\n');
      cli::WorldOptions o;
      o.crop = parts.size() > 0 ? parts[0] : "";
      o.resize = parts.size() > 1 ? parts[1] : "";
      // --resize WxH builds the W x H grid the user asked for (up to max_grid_cells): the
      // cost is the size requested, not a parser fault (913x4321 took 26 s here under ASan,
      // 3 s in release). Sizes over 2^16 cells are left out so the budget goes to parsing.
      {
        unsigned long rw = 0, rh = 0;
        char tail = 0;
        if (std::sscanf(o.resize.c_str(), "%lux%lu%c", &rw, &rh, &tail) == 2 && rw * rh > (1ul << 16)) return 0;
      }
      if (parts.size() > 2) o.resample = parts[2];
      if (parts.size() > 3) o.input_format = parts[3];
      o.threshold = (data[1] % 5) * 0.25;
      o.largest_component = data[1] & 128;
      std::optional<World> w;
      if (fuzz::accepts([&] { w.emplace(cli::load_world(image_path(), o)); }))
        fuzz::check(w->grid_size() > 0, "load_world gave an empty grid");
      break;
    }
    case 4: {
      CLI::App app("fuzz");
      cli::ModelOptions mo;
      Limits limits;
      cli::WorldOptions wo;
      cli::add_model_options(&app, mo);
      cli::add_limit_options(&app, limits);
      cli::add_world_options(&app, wo);
      auto args = split(text, '\n');
      if (args.size() > 64) args.resize(64);
      std::vector<std::string> rev(args.rbegin(), args.rend());  // CLI11 wants them reversed
      try {
        app.parse(rev);
      } catch (const CLI::ParseError&) {
        break;
      } catch (const InputError&) {
        break;
      }
      fuzz::accepts([&] { (void)mo.choice(); });
      break;
    }
    case 5: {
      const std::size_t length = std::size_t{997} * data[1];
      std::size_t every = 0;
      if (fuzz::accepts([&] { every = cli::parse_frames_every(text, length); })) {
        fuzz::check((every == 0) == (text == "ends"), "--frames: every = 0 for a value other than 'ends'");
        if (text == "auto") fuzz::check(every * 8 >= length && (every == 1 || (every - 1) * 8 < length), "--frames auto: not about 8 frames");
        if (text.rfind("every:", 0) == 0) fuzz::check(std::to_string(every) == text.substr(6 + text.substr(6).find_first_not_of('0')), "--frames every:K: K differs");
      }
      break;
    }
  }
  return 0;
}
