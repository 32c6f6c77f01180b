// `tiltlab render` and `tiltlab replay` as processes: pictures of the promised size and
// content, JSON fields, and one-line errors with exit 1 for every kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "image_check.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using tilt::render::test::Image;
using tilt::test::first_line;
using tilt::test::run_tiltlab;

namespace {
fs::path dir() { return tilt::render::test::scratch_dir("tilt_cli_render"); }
fs::path write(const std::string& name, const std::string& text) {
  fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p;
}
const std::string world_text = "#######\n#.....#\n#.##..#\n#.....#\n#######\n";
}  // namespace

TEST(CliRender, HelpExitsZero) {
  for (const char* cmd : {"render", "replay"}) {
    auto r = run_tiltlab({cmd, "--help"});
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--plan"), std::string::npos) << cmd;
  }
}

TEST(CliRender, WorldPngMatchesJsonSizeAndShowsCells) {
  auto w = write("w.tilt", world_text);
  auto png = dir() / "w.png";
  auto r = run_tiltlab({"render", w.string(), "-o", png.string(), "--cell-size", "20", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "png");
  EXPECT_EQ(j["frames"], 1);
  EXPECT_EQ(j["unique"], 13);
  Image img = tilt::render::test::read_png(png.string());
  ASSERT_TRUE(img.ok);
  EXPECT_EQ(img.width, static_cast<int>(std::ceil(j["width"].get<double>())));
  EXPECT_EQ(img.height, static_cast<int>(std::ceil(j["height"].get<double>())));
  double x0 = (j["width"].get<double>() - 7 * 20) / 2, y0 = 8;
  auto at = [&](int cx, int cy) { return img.at(int(x0 + cx * 20 + 10), int(y0 + cy * 20 + 10)); };
  EXPECT_LT(Image::r(at(0, 0)), 100);                          // wall
  EXPECT_LT(Image::r(at(2, 2)), 100);                          // inner obstacle
  EXPECT_GT(Image::b(at(1, 1)), Image::r(at(1, 1)) + 60);      // particle (every free cell full)
}

TEST(CliRender, PlanFramesSvgAndPdf) {
  auto w = write("w2.tilt", world_text);
  auto svg = dir() / "f.svg";
  auto r = run_tiltlab({"render", w.string(), "--plan", "ulrdlu", "--frames", "every:2", "-o", svg.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);  // steps 0, 2, 4, 6
  EXPECT_EQ(j["plan_length"], 6);
  EXPECT_EQ(j["verified"], true);
  auto sim = nlohmann::json::parse(run_tiltlab({"simulate", w.string(), "--moves", "ulrdlu", "--json"}).out);
  EXPECT_EQ(j["unique"], sim["unique"]);
  EXPECT_EQ(j["collected"], sim["collected"]);
  EXPECT_EQ(tilt::render::test::xml_problem(tilt::render::test::slurp(svg.string())), "");
  auto pdf = dir() / "f.pdf";
  auto plan = write("plan.txt", "; collect\nul\nrd lu\n");
  r = run_tiltlab({"render", w.string(), "--plan-file", plan.string(), "-o", pdf.string(), "--particles", "large"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(tilt::render::test::slurp(pdf.string()).substr(0, 5), "%PDF-");
}

TEST(CliRender, BadInputIsOneLineAndExitOne) {
  auto w = write("w3.tilt", world_text);
  auto badplan = write("bad_plan.txt", "ul\nrdx\n");
  struct Case {
    std::vector<std::string> args;
    std::string expect;  // start of the error line
  };
  const std::vector<Case> cases = {
      {{"render", w.string(), "-o", (dir() / "x.gif").string()}, (dir() / "x.gif").string() + ": unknown picture format"},
      {{"render", w.string(), "--plan", "ux", "-o", (dir() / "x.png").string()}, "--plan:1:2:"},
      {{"render", w.string(), "--plan-file", badplan.string(), "-o", (dir() / "x.png").string()}, badplan.string() + ":2:3:"},
      {{"render", w.string(), "--plan", "ud", "--frames", "every:0", "-o", (dir() / "x.png").string()}, "--frames:"},
      {{"render", w.string(), "--highlight", "a=99,1", "-o", (dir() / "x.png").string()}, "--highlight:"},
      {{"render", (dir() / "missing.tilt").string(), "-o", (dir() / "x.png").string()}, (dir() / "missing.tilt").string()},
      {{"render", w.string(), "-o", "/nonexistent-dir/x.png"}, "/nonexistent-dir/x.png:"},
      {{"replay", w.string(), "-o", (dir() / "p.html").string()}, "--plan:"},
      {{"replay", w.string(), "--plan", "uq", "-o", (dir() / "p.html").string()}, "--plan:1:2:"},
      {{"replay", w.string(), "--plan", "ud", "-o", "/nonexistent-dir/p.html"}, "/nonexistent-dir/p.html:"},
  };
  for (const auto& c : cases) {
    auto r = run_tiltlab(c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args[1] << " " << c.args.back() << "\n" << r.err;
    EXPECT_EQ(first_line(r.err).rfind(c.expect, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(CliReplay, PageAndJsonAgreeWithSimulate) {
  auto w = write("w4.tilt", world_text);
  auto page = dir() / "page.html";
  const std::string plan = "ulullddrru";
  auto r = run_tiltlab({"replay", w.string(), "--plan", plan, "-o", page.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  auto sim = nlohmann::json::parse(run_tiltlab({"simulate", w.string(), "--moves", plan, "--json"}).out);
  EXPECT_EQ(j["unique"], sim["unique"]);
  EXPECT_EQ(j["steps"], plan.size());
  EXPECT_EQ(j["verified"], true);
  std::string html = tilt::render::test::slurp(page.string());
  EXPECT_EQ(j["bytes"], html.size());
  EXPECT_NE(html.find("\"plan\":\"" + plan + "\""), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing fetched from the network
}

