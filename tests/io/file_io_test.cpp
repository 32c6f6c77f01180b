// The checked reader and writers of tilt/io/file_io.hpp (issue 24): what is not a regular
// file or standard input is refused at once (a FIFO without a writer used to block `info`
// for ever), every input stops at its cap (an endless standard input included), and a
// write to a full device is an error instead of a silent loss.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/io/world_io.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("tilt_file_io_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const tilt::InputError& e) {
    return e.located();
  }
  return "no error";
}

// Runs f with file descriptor `fd` (0 or 1) replaced by `path` opened with `flags`.
template <typename F>
void with_fd(int fd, const char* path, int flags, F f) {
  std::cout.flush();
  std::fflush(nullptr);
  const int saved = dup(fd);
  const int repl = open(path, flags);
  ASSERT_GE(repl, 0) << path;
  dup2(repl, fd);
  close(repl);
  f();
  dup2(saved, fd);
  close(saved);
}

TEST(ReadInput, ReadsARegularFile) {
  const auto p = (scratch() / "a.txt").string();
  std::ofstream(p) << "abc\n";
  EXPECT_EQ(tilt::io::read_input(p), "abc\n");
}

TEST(ReadInput, RefusesWhatIsNotARegularFile) {
  const auto d = scratch().string();
  EXPECT_EQ(error_of([&] { tilt::io::read_input(d); }), d + ": cannot read: is a directory");
  EXPECT_EQ(error_of([] { tilt::io::read_input("/dev/zero"); }),
            "/dev/zero: cannot read: a character device, not a regular file or standard input");
  // A FIFO without a writer: opening for reading used to block for ever.
  const auto fifo = (scratch() / "fifo.tilt").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { tilt::io::read_world(fifo); }),
            fifo + ": cannot read: a named pipe (FIFO), not a regular file or standard input");
}

TEST(ReadInput, NamesTheReasonAFileCannotBeOpened) {
  const auto loop = (scratch() / "loop.tilt").string();
  fs::create_symlink(loop, loop);
  EXPECT_EQ(error_of([&] { tilt::io::read_input(loop); }),
            loop + ": cannot open: too many levels of symbolic links (a symlink loop?)");
  const auto missing = (scratch() / "missing.tilt").string();
  EXPECT_EQ(error_of([&] { tilt::io::read_input(missing); }), missing + ": cannot open: no such file");
  EXPECT_EQ(error_of([] { tilt::io::read_input(""); }), "the file name is empty");
}

TEST(ReadInput, StopsAtTheCap) {
  const auto p = (scratch() / "big.txt").string();
  std::ofstream(p) << std::string(1000, 'x');
  EXPECT_EQ(tilt::io::read_input(p, 1000).size(), 1000u);
  EXPECT_EQ(error_of([&] { tilt::io::read_input(p, 999); }), p + ": file too large (limit 999 bytes)");
  // Standard input is read (it is what the user gave), but an endless one stops at the cap.
  with_fd(0, "/dev/zero", O_RDONLY, [] {
    EXPECT_EQ(error_of([] { tilt::io::read_input("/dev/stdin", 1 << 20); }),
              "/dev/stdin: file too large (limit 1048576 bytes)");
  });
  with_fd(0, p.c_str(), O_RDONLY, [] { EXPECT_EQ(tilt::io::read_input("/dev/stdin").size(), 1000u); });
}

TEST(WriteOutput, AFullDeviceIsAnError) {
  const auto p = (scratch() / "out.txt").string();
  tilt::io::write_output(p, "hello");
  EXPECT_EQ(tilt::io::read_input(p), "hello");
  EXPECT_EQ(error_of([] { tilt::io::write_output("/dev/full", "hello"); }),
            "/dev/full: write failed: no space left on device");
  EXPECT_EQ(error_of([&] { tilt::io::write_output((scratch() / "no" / "such").string(), "x"); }),
            (scratch() / "no" / "such").string() + ": cannot open for writing: no such file");
}

TEST(WriteOutput, FinishStdoutReportsALostResult) {
  std::string err;
  with_fd(1, "/dev/full", O_WRONLY, [&] {
    std::cout << "a result that cannot be written\n";
    std::printf("and one through stdio\n");
    err = error_of([] { tilt::io::finish_stdout(); });
    std::cout.clear();
    std::clearerr(stdout);
  });
  // ": no space left on device" follows when the loss is found at this flush (stdout a pipe
  // or file, as under ctest); a terminal's line buffering loses it earlier, without errno.
  EXPECT_EQ(err.rfind("<stdout>: write failed", 0), 0u) << err;
  EXPECT_NO_THROW(tilt::io::finish_stdout());
}

}  // namespace
