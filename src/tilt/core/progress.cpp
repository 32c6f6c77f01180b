// The live progress line: \r + text + "erase to end of line", redrawn on a timer.
#include "tilt/core/progress.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>

namespace tilt {

namespace {
std::atomic<bool> quiet_flag{false};
}

void set_progress_quiet(bool quiet) { quiet_flag.store(quiet); }
bool progress_quiet() { return quiet_flag.load(); }

std::string compact_count(double v) {
  char buf[32];
  if (v < 1000) std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (v < 1e6) std::snprintf(buf, sizeof buf, "%.1fk", v / 1e3);
  else if (v < 1e9) std::snprintf(buf, sizeof buf, "%.1fM", v / 1e6);
  else std::snprintf(buf, sizeof buf, "%.1fG", v / 1e9);
  return buf;
}

std::string format_progress(const std::string& label, const ProgressState& s, double seconds) {
  std::string line = "[" + label + "]";
  if (!s.note.empty()) line += " " + s.note;
  if (s.total) {
    char buf[96];
    const double total = static_cast<double>(*s.total), done = static_cast<double>(s.nodes);
    std::snprintf(buf, sizeof buf, " %llu/%llu done (%.0f%%), %llu failed", static_cast<unsigned long long>(s.nodes),
                  static_cast<unsigned long long>(*s.total), total > 0 ? 100 * done / total : 100.0,
                  static_cast<unsigned long long>(s.failed));
    line += buf;
    if (done > 0 && done < total) {
      const double left = seconds / done * (total - done);
      if (left < 60) std::snprintf(buf, sizeof buf, ", ETA %.0fs", left);
      else if (left < 7200) std::snprintf(buf, sizeof buf, ", ETA %.0fm%02.0fs", std::floor(left / 60), std::fmod(left, 60));
      else std::snprintf(buf, sizeof buf, ", ETA %.0fh%02.0fm", std::floor(left / 3600), std::floor(std::fmod(left, 3600) / 60));
      line += buf;
    }
    std::snprintf(buf, sizeof buf, ", %.1fs", seconds);
    return line + buf;
  }
  line += " nodes " + compact_count(static_cast<double>(s.nodes));
  line += " depth " + std::to_string(s.depth);
  if (s.lower || s.upper) {
    line += " bounds [" + (s.lower ? std::to_string(*s.lower) : std::string("?")) + ", " +
            (s.upper ? std::to_string(*s.upper) : std::string("?")) + "]";
  }
  double rate = seconds > 0 ? static_cast<double>(s.nodes) / seconds : 0;
  line += " rate " + compact_count(rate) + "/s";
  char t[32];
  std::snprintf(t, sizeof t, " %.1fs", seconds);
  return line + t;
}

Progress::Progress(std::string label, Mode mode, std::FILE* out, double interval_seconds)
    : label_(std::move(label)),
      out_(out),
      enabled_(mode == Mode::Always || (mode == Mode::Lines && !progress_quiet() && out != nullptr) ||
               (mode == Mode::Auto && !progress_quiet() && out != nullptr && ::isatty(::fileno(out)))),
      lines_(mode == Mode::Lines),
      always_(mode == Mode::Always),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      interval_(interval_seconds) {}

Progress::~Progress() { finish(); }

void Progress::update(const ProgressState& s) {
  state_ = s;
  if (!enabled_) return;
  if ((++calls_ & 63u) != 1u && drawn_) return;  // look at the clock every 64 calls
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < interval_) return;
  draw();
}

void Progress::update(std::uint64_t nodes, std::uint64_t depth, std::optional<std::uint64_t> lower,
                      std::optional<std::uint64_t> upper) {
  ProgressState s;
  s.nodes = nodes;
  s.depth = depth;
  s.lower = lower;
  s.upper = upper;
  s.note = state_.note;
  update(s);
}

void Progress::draw() {
  if (!enabled_ || (!always_ && progress_quiet())) return;  // quiet since: a sweep's child process
  last_ = std::chrono::steady_clock::now();
  double secs = std::chrono::duration<double>(last_ - start_).count();
  if (lines_) std::fprintf(out_, "%s\n", format_progress(label_, state_, secs).c_str());
  else std::fprintf(out_, "\r%s\x1b[K", format_progress(label_, state_, secs).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (enabled_ && drawn_ && !lines_) {
    std::fprintf(out_, "\r\x1b[K");
    std::fflush(out_);
  }
  drawn_ = false;
}

}  // namespace tilt
