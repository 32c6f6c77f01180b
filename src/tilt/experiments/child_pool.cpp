// Child processes for the runs of a sweep (child_pool.hpp).
#include "tilt/experiments/child_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "tilt/core/progress.hpp"

namespace tilt::experiments {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t task = 0;
  Clock::time_point start;
  std::string output;
  bool killed = false;
};

[[noreturn]] void child_main(int fd, std::size_t task, const ChildLimits& limits,
                             const std::function<std::string(std::size_t)>& work) {
  set_progress_quiet(true);  // many runs at once: the parent draws the one progress line
  if (limits.address_space_mb) {
    const rlim_t bytes = static_cast<rlim_t>(limits.address_space_mb) << 20;
    const rlimit rl{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &rl);
  }
  int code = 0;
  try {
    const std::string out = work(task);
    std::size_t sent = 0;
    while (sent < out.size()) {
      const ssize_t n = ::write(fd, out.data() + sent, out.size() - sent);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        code = 4;
        break;
      }
      sent += static_cast<std::size_t>(n);
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tiltlab: run %zu: out of memory\n", task);
    code = 5;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tiltlab: run %zu: %s\n", task, e.what());
    code = 3;
  }
  ::close(fd);
  std::fflush(nullptr);
  ::_exit(code);  // no atexit handlers, no destructors of the parent's objects
}

std::string describe(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  const int code = WEXITSTATUS(status);
  if (code == 5) return "out of memory";
  if (code == 3) return "internal error (see stderr)";
  return "exit status " + std::to_string(code);
}

}  // namespace

void run_in_children(const std::vector<std::size_t>& tasks, unsigned jobs, const ChildLimits& limits,
                     const std::function<std::string(std::size_t)>& work,
                     const std::function<void(const ChildOutcome&)>& done) {
  if (jobs == 0) jobs = 1;
  std::vector<Child> running;
  std::size_t next = 0;
  std::fflush(nullptr);  // nothing buffered may be written twice by a child
  while (next < tasks.size() || !running.empty()) {
    while (running.size() < jobs && next < tasks.size()) {
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
      const std::size_t task = tasks[next++];
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        ::close(fds[0]);
        for (const auto& c : running) ::close(c.fd);
        child_main(fds[1], task, limits, work);
      }
      ::close(fds[1]);
      running.push_back({pid, fds[0], task, Clock::now(), {}, false});
    }
    std::vector<pollfd> polls;
    for (const auto& c : running) polls.push_back({c.fd, POLLIN, 0});
    const int n = ::poll(polls.data(), polls.size(), 200);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    for (std::size_t k = running.size(); k-- > 0;) {
      Child& c = running[k];
      const double secs = std::chrono::duration<double>(Clock::now() - c.start).count();
      if (limits.kill_after_seconds > 0 && secs > limits.kill_after_seconds && !c.killed) {
        ::kill(c.pid, SIGKILL);
        c.killed = true;
      }
      if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[65536];
      const ssize_t got = ::read(c.fd, buf, sizeof buf);
      if (got > 0) {
        c.output.append(buf, static_cast<std::size_t>(got));
        continue;
      }
      if (got < 0 && errno == EINTR) continue;
      ::close(c.fd);  // end of the child's result: collect it
      int status = 0;
      while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
      }
      ChildOutcome out;
      out.task = c.task;
      out.seconds = std::chrono::duration<double>(Clock::now() - c.start).count();
      out.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !c.killed;
      if (out.ok) out.output = std::move(c.output);
      else out.failure = c.killed ? "killed after " + std::to_string(static_cast<long>(limits.kill_after_seconds)) + " s (hard time limit)"
                                  : describe(status);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      done(out);
    }
  }
}

}  // namespace tilt::experiments
