// Issue 24 through the program: inputs that cannot be committed to tests/data/bad (a FIFO,
// a symlink loop, an empty argument, an endless standard input, formulas of megabytes) must
// each give one line and exit 1 — no hang, no unbounded memory, no exit 2. Endless inputs
// run under `ulimit -v` (2 GiB of address space), so a reader without a cap fails the test
// by running out of memory instead of taking the machine's.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "limits/limits_support.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::limits::scratch;
using tilt::test::limits::tiltlab;
using tilt::test::limits::write_file;

void expect_one_line(const tilt::test::ProgramResult& r, const std::string& line) {
  EXPECT_FALSE(r.timed_out) << "hangs";
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, line + "\n");
  EXPECT_EQ(r.out, "");
}

// `sh -c "ulimit -v 2097152; tiltlab ARGS < INPUT"`.
tilt::test::ProgramResult tiltlab_with_stdin(const std::string& args, const std::string& input) {
  return tilt::test::run_program(
      {"/bin/sh", "-c", "ulimit -v 2097152; exec '" + std::string(TILTLAB_EXE) + "' " + args + " < " + input}, 120);
}

TEST(ReaderLimits, FifoWithoutWriterIsRefusedAtOnce) {
  const auto fifo = (scratch() / "fifo.tilt").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_one_line(tiltlab({"info", fifo}, 20),
                  fifo + ": cannot read: a named pipe (FIFO), not a regular file or standard input");
}

TEST(ReaderLimits, SymlinkLoopAndEmptyNameSayWhat) {
  const auto loop = (scratch() / "loop.tilt").string();
  fs::create_symlink(loop, loop);
  expect_one_line(tiltlab({"info", loop}), loop + ": cannot open: too many levels of symbolic links (a symlink loop?)");
  expect_one_line(tiltlab({"info", ""}), "the file name is empty");
}

TEST(ReaderLimits, WktThatIsADirectoryOrADevice) {
  const auto dir = (scratch() / "folder.wkt").string();
  fs::create_directories(dir);
  expect_one_line(tiltlab({"convert", dir, (scratch() / "o.tilt").string(), "--cell-size", "1"}),
                  dir + ": cannot read: is a directory");
  const auto zero = (scratch() / "zero.wkt").string();
  fs::create_symlink("/dev/zero", zero);
  expect_one_line(tiltlab({"convert", zero, (scratch() / "o.tilt").string(), "--cell-size", "1"}),
                  zero + ": cannot read: a character device, not a regular file or standard input");
}

TEST(ReaderLimits, EndlessStandardInputStopsAtEachReadersCap) {
  if (tilt::test::address_sanitizer) GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow memory: the tiltlab child cannot start under the 2 GiB ulimit -v that bounds this test";
  const auto out = (scratch() / "o.tilt").string();
  expect_one_line(tiltlab_with_stdin("reduce /dev/stdin -o '" + out + "'", "/dev/zero"),
                  "/dev/stdin: file too large (limit 33554432 bytes)");
  const auto wkt = (scratch() / "stdin.wkt").string();
  fs::create_symlink("/dev/stdin", wkt);
  expect_one_line(tiltlab_with_stdin("convert '" + wkt + "' '" + out + "' --cell-size 1", "/dev/zero"),
                  wkt + ": file too large (limit 16777216 bytes)");
  const auto world = write_file("w.tilt", "#####\n#.o.#\n#####\n");
  expect_one_line(tiltlab_with_stdin("render '" + world + "' -o '" + (scratch() / "p.svg").string() +
                                         "' --plan-file /dev/stdin",
                                     "/dev/zero"),
                  "/dev/stdin: file too large (limit 536870912 bytes)");
  // A regular file given as standard input is read like any file.
  const auto r = tiltlab_with_stdin("info /dev/stdin --json", "'" + world + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(ReaderLimits, FormulasTooLargeForAWorldAreBadInput) {
  // Valid formulas that used to exit 2 (too many cells, out of memory, a width overflow).
  for (int n : {300, 3000, 20000}) {
    std::string cnf = "p cnf " + std::to_string(n) + " " + std::to_string(n) + "\n";
    for (int v = 1; v <= n; ++v) cnf += std::to_string(v) + " 0\n";
    const auto path = write_file("units" + std::to_string(n) + ".cnf", cnf);
    const auto r = tiltlab({"reduce", path, "-o", (scratch() / "u.tilt").string()});
    EXPECT_EQ(r.exit_code, 1) << n << ": " << r.err;
    EXPECT_EQ(r.err.rfind(path + ": formula too large for a world", 0), 0u) << r.err;  // the file named
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::string cnf = "p cnf 1 1\n";
  for (int k = 0; k < 1000000; ++k) cnf += "1 ";
  const auto path = write_file("wide.cnf", cnf + "0\n");
  const auto r = tiltlab({"reduce", path, "-o", (scratch() / "w.tilt").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("widest clause 1000000 literals"), std::string::npos) << r.err;
}

// main.cpp calls tilt::io::finish_stdout() after the command: a lost result is exit 1.
TEST(ReaderLimits, OutputLostOnAFullDeviceIsExit1) {
  const auto world = write_file("w.tilt", "#####\n#.o.#\n#####\n");
  const auto r = tilt::test::run_program({"/bin/sh", "-c", "exec '" + std::string(TILTLAB_EXE) + "' info '" + world + "' > /dev/full"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "<stdout>: write failed: no space left on device\n");
}

}  // namespace
