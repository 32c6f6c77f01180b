#pragma once
// Runs a program as a child process for the CLI tests: argv is passed as-is (no shell, so
// no quoting bugs), stdout and stderr are captured separately, the exit status is kept,
// and a timeout kills a program that hangs (reported, not waited for forever).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tilt::test {

/// What a child process did.
struct ProgramResult {
  int exit_code = -1;      ///< exit status (0..255), or -1 when killed by a signal
  int signal = 0;          ///< signal that ended the process (0 = exited normally)
  bool timed_out = false;  ///< killed because it ran past the timeout
  std::string out;         ///< everything written to stdout
  std::string err;         ///< everything written to stderr
};

/// Runs argv[0] (a path) with the arguments argv[1..]; `input` is written to its stdin.
/// The process is killed after `timeout_seconds`.
inline ProgramResult run_program(const std::vector<std::string>& argv, double timeout_seconds = 120,
                                 const std::string& input = {}) {
  ProgramResult r;
  int out_pipe[2], err_pipe[2], in_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0 || pipe(in_pipe) != 0) {
    r.err = "pipe failed";
    return r;
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(in_pipe[0], 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) close(fd);
    execv(args[0], args.data());
    const char msg[] = "run_program: exec failed\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  // Feed stdin (small inputs; larger ones would need to be interleaved with reading).
  signal(SIGPIPE, SIG_IGN);
  if (!input.empty()) (void)!write(in_pipe[1], input.data(), input.size());
  close(in_pipe[1]);
  if (pid < 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    r.err = "fork failed";
    return r;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[65536];
  while (open_fds > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    const int n = poll(fds, 2, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (n < 0 && errno != EINTR) break;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = read(fds[k].fd, buf, sizeof buf);
      if (got > 0) {
        sinks[k]->append(buf, static_cast<std::size_t>(got));
      } else if (got == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  return r;
}

/// Whether this test program was built with AddressSanitizer (scripts/sanitize.sh): its
/// shadow memory (terabytes of address space) cannot live under an address-space limit
/// (ulimit -v, ChildLimits::address_space_mb), and it turns a deliberate SIGSEGV into its own
/// report, so the tests of those mechanisms skip there (they run in every other build).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool address_sanitizer = true;
#else
inline constexpr bool address_sanitizer = false;
#endif

/// `mpiexec -np RANKS COMMAND…` for a test. Under AddressSanitizer the ranks keep every check
/// but the leak check: Open MPI leaves its own allocations at exit, in frames without names.
inline std::vector<std::string> mpirun(const std::string& mpiexec, int ranks, const std::vector<std::string>& command) {
  std::vector<std::string> v;
  if (const char* a = std::getenv("ASAN_OPTIONS"); a && *a) v = {"/usr/bin/env", std::string("ASAN_OPTIONS=") + a + ":detect_leaks=0"};
  v.insert(v.end(), {mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)});
  v.insert(v.end(), command.begin(), command.end());
  return v;
}

#ifdef TILTLAB_EXE
/// Runs the tiltlab program built with the tests with the given arguments.
inline ProgramResult run_tiltlab(const std::vector<std::string>& args, double timeout_seconds = 120,
                                 const std::string& input = {}) {
  std::vector<std::string> argv{TILTLAB_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, timeout_seconds, input);
}
#endif

/// First line of a text (without the newline), for asserting one-line error messages.
inline std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// Fixture with a scratch folder per test (named after the prefix, process and test),
/// removed at the end; write() puts a file there and returns its path.
class ScratchDirTest : public ::testing::Test {
 protected:
  explicit ScratchDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::to_string(getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace tilt::test
