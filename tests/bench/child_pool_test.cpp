// Child processes for runs: results in any number of jobs, crashes, exceptions, the hard
// time limit and the memory limit each end only their own run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <new>
#include <stdexcept>
#include <vector>

#include "cli/run_program.hpp"
#include "tilt/experiments/child_pool.hpp"

using namespace tilt::experiments;

namespace {

std::map<std::size_t, ChildOutcome> run(const std::vector<std::size_t>& tasks, unsigned jobs, const ChildLimits& limits,
                                        const std::function<std::string(std::size_t)>& work) {
  std::map<std::size_t, ChildOutcome> out;
  run_in_children(tasks, jobs, limits, work, [&](const ChildOutcome& o) { out[o.task] = o; });
  return out;
}

}  // namespace

TEST(ChildPool, SameResultsWithAnyNumberOfJobs) {
  std::vector<std::size_t> tasks;
  for (std::size_t k = 0; k < 20; ++k) tasks.push_back(k);
  // A long result checks that big outputs cross the pipe whole.
  const auto work = [](std::size_t k) { return std::string(k * 10000, static_cast<char>('a' + k)); };
  const auto one = run(tasks, 1, {}, work);
  const auto three = run(tasks, 3, {}, work);
  ASSERT_EQ(one.size(), 20u);
  ASSERT_EQ(three.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_TRUE(one.at(k).ok);
    EXPECT_EQ(one.at(k).output, work(k));
    EXPECT_EQ(three.at(k).output, work(k));
  }
}

TEST(ChildPool, FailuresStayInTheirRun) {
  if (tilt::test::address_sanitizer) GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow memory: a child under the 512 MiB address-space limit this test sets cannot start ('Failed to mmap')";
  ChildLimits limits;
  limits.kill_after_seconds = 1;
  limits.address_space_mb = 512;
  const auto out = run({0, 1, 2, 3, 4}, 2, limits, [](std::size_t k) -> std::string {
    if (k == 1) std::raise(SIGSEGV);
    if (k == 2) throw std::runtime_error("boom");
    if (k == 3) sleep(30);
    if (k == 4) {
      std::vector<char> big(std::size_t{2} << 30, 1);  // more than the address space allowed
      return std::to_string(big.size());
    }
    return "fine";
  });
  ASSERT_EQ(out.size(), 5u);
  EXPECT_TRUE(out.at(0).ok);
  EXPECT_EQ(out.at(0).output, "fine");
  EXPECT_FALSE(out.at(1).ok);
  EXPECT_NE(out.at(1).failure.find("signal 11"), std::string::npos) << out.at(1).failure;
  EXPECT_FALSE(out.at(2).ok);
  EXPECT_NE(out.at(2).failure.find("internal error"), std::string::npos) << out.at(2).failure;
  EXPECT_FALSE(out.at(3).ok);
  EXPECT_NE(out.at(3).failure.find("hard time limit"), std::string::npos) << out.at(3).failure;
  EXPECT_LT(out.at(3).seconds, 10);
  EXPECT_FALSE(out.at(4).ok);
  EXPECT_EQ(out.at(4).failure, "out of memory");
}
