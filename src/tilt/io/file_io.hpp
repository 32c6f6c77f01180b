#pragma once
// Reading input files and writing output, checked: every reader (worlds, WKT, DIMACS, plan
// files) reads its file through read_input, and every writer that must not lose data
// silently writes through write_output / finish_stdout. read_input never blocks on a named
// pipe or a device (it opens without blocking and refuses anything but a regular file or
// the process's own standard input), and stops at a byte cap instead of reading an endless
// input (/dev/zero) until memory runs out. Errors are tilt::InputError naming the path and
// the system's reason in one line (no such file, a symlink loop, is a directory, ...).
#include <cstdint>
#include <string>
#include <string_view>

namespace tilt::io {

/// Largest input file a reader accepts unless it asks for less (512 MiB: a .tilt world of
/// max_grid_cells cells with its line ends fits).
inline constexpr std::uint64_t max_input_bytes = std::uint64_t{1} << 29;

/// The whole content of `path`: a regular file, or the process's standard input named `-`
/// or by a path such as /dev/stdin. Throws InputError(path, 0, 0, ...) for an empty name, a file
/// that cannot be opened (the reason: no such file, symlink loop, permission denied, ...),
/// a directory, a FIFO, device or socket that is not standard input, more than `max_bytes`
/// bytes ("file too large (limit N bytes)"), or a read error.
std::string read_input(const std::string& path, std::uint64_t max_bytes = max_input_bytes);

/// Writes `bytes` to `path` (created or truncated). Throws InputError(path, 0, 0, ...) when
/// the file cannot be opened or a write fails (e.g. "write failed: no space left on device").
void write_output(const std::string& path, std::string_view bytes);

/// Flushes standard output (std::cout and C stdio) and throws InputError("<stdout>", 0, 0,
/// "write failed: ...") when anything written to it was lost, e.g. on a full device. The
/// program calls it once after a command has printed, so a lost result is exit 1, not 0.
void finish_stdout();

}  // namespace tilt::io
