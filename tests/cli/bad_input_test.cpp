// Every malformed input under tests/data/bad/ is run through the program as a process.
// Each case is a sidecar NAME.expect (the input file NAME next to it, if any):
//   args: <arguments separated by single spaces>   (optional; default "info {file}")
//   exit: <status>
//   stderr: <the exact one line the program must print on stderr>
// {file} is the input's path, {dir} the folder, {tmp} a scratch folder. The program must
// exit with the status, print exactly that one line and nothing on stdout, and neither
// crash nor hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_program.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path bad_dir = fs::path(TILT_SOURCE_DIR) / "tests" / "data" / "bad";

std::vector<std::string> expect_files() {
  std::vector<std::string> out;
  if (!fs::exists(bad_dir)) return out;
  for (const auto& e : fs::directory_iterator(bad_dir))
    if (e.path().extension() == ".expect") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, GivesOneLineAndTheExitStatus) {
  const fs::path expect = bad_dir / GetParam();
  const std::string input = (bad_dir / expect.stem()).string();
  const fs::path tmp = fs::temp_directory_path() / ("tiltlab_bad_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  std::ifstream f(expect);
  std::string line, args = "info {file}", want_err;
  int want_exit = -1;
  bool have_err = false;
  while (std::getline(f, line)) {
    if (line.rfind("args: ", 0) == 0 || line == "args:") args = line.size() > 6 ? line.substr(6) : "";
    if (line.rfind("exit: ", 0) == 0) want_exit = std::stoi(line.substr(6));
    if (line.rfind("stderr: ", 0) == 0) {
      want_err = line.substr(8);
      have_err = true;
    }
  }
  ASSERT_GE(want_exit, 0) << expect << " has no 'exit:' line";
  ASSERT_TRUE(have_err) << expect << " has no 'stderr:' line";
  auto subst = [&](std::string s) {
    s = replace_all(s, "{file}", input);
    s = replace_all(s, "{dir}", bad_dir.string());
    return replace_all(s, "{tmp}", tmp.string());
  };
  std::vector<std::string> argv;
  std::istringstream words(args);
  for (std::string w; words >> w;) argv.push_back(subst(w));
  const auto r = tilt::test::run_tiltlab(argv, 30);
  fs::remove_all(tmp);
  EXPECT_FALSE(r.timed_out) << "hangs";
  EXPECT_EQ(r.signal, 0) << "crashed with signal " << r.signal;
  EXPECT_EQ(r.exit_code, want_exit) << r.err;
  EXPECT_EQ(r.err, subst(want_err) + "\n");
  EXPECT_EQ(r.out, "");
}

std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = fs::path(info.param).stem().string();
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(expect_files()), case_name);

TEST(BadInputSet, HasAtLeastTwentyFiveCases) { EXPECT_GE(expect_files().size(), 25u); }

}  // namespace
