// `info` and `simulate` as processes on every world in ../shared/worlds (skipped when the
// folder is absent), all four motion models (two on the biggest worlds); the README's
// facts through the program.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::run_tiltlab;

std::vector<std::string> shared_worlds() {
  std::vector<std::string> out;
  const auto dir = tilt::test::shared_path("worlds");
  if (!dir) return out;
  for (const auto& e : fs::recursive_directory_iterator(*dir)) {
    const auto ext = e.path().extension().string();
    if (ext == ".map" || ext == ".png" || ext == ".tilt") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json run_json(const std::vector<std::string>& args) {
  const auto r = run_tiltlab(args, 120);
  EXPECT_EQ(r.exit_code, 0) << args[1] << ": " << r.err;
  EXPECT_EQ(r.err, "");
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(SharedWorldsCli, InfoAndSimulateOnEveryWorld) {
  const auto worlds = shared_worlds();
  if (worlds.empty()) GTEST_SKIP() << "../shared/worlds not present";
  for (const auto& w : worlds) {
    const auto info = run_json({"info", w, "--json"});
    ASSERT_TRUE(info.contains("free_cells")) << w;
    EXPECT_EQ(info["free_cells"].get<long>() + info["obstacle_cells"].get<long>(),
              info["width"].get<long>() * info["height"].get<long>() * info["layers"].get<long>())
        << w;
    EXPECT_TRUE(info["diameter_exact"].get<bool>()) << w;
    // All four models on the worlds up to 20,000 free cells; on the big ones (maze512,
    // bootybay, Boston, the full leaf picture) two, to keep the default suite quick.
    const bool big = info["free_cells"].get<long>() > 20000;
    for (const char* model : {"discrete", "maximal"}) {
      for (const char* size : {"small", "large"}) {
        if (big && (std::string(model) == "discrete") != (std::string(size) == "small")) continue;
        const auto s = run_json({"simulate", w, "--moves", "ldruuldr", "--model", model, "--particles", size, "--json"});
        ASSERT_TRUE(s.contains("final")) << w << " " << model << " " << size;
        EXPECT_EQ(s["unique"].get<std::size_t>(), s["final"].size()) << w;
        EXPECT_GE(s["unique"].get<long>(), 1) << w;
        if (std::string(size) == "large") {  // large particles never merge and (no targets) are never absorbed
          EXPECT_EQ(s["unique"], info["particles"]) << w << " " << model;
        }
      }
    }
  }
}

TEST(SharedWorldsCli, ReadmeFactsThroughTheProgram) {
  const auto boston = tilt::test::shared_path("worlds/movingai/Boston_0_256.map");
  const auto maze = tilt::test::shared_path("worlds/movingai/maze512-1-0.map");
  const auto leaf_map = tilt::test::shared_path("worlds/leaf/leafBW_8493.map");
  const auto leaf_png = tilt::test::shared_path("worlds/leaf/leafBW.png");
  const auto big_png = tilt::test::shared_path("worlds/leaf/leafBWbig.png");
  if (!boston || !maze || !leaf_map || !leaf_png || !big_png) GTEST_SKIP() << "../shared/worlds not present";
  EXPECT_EQ(run_json({"info", boston->string(), "--json"})["components"], 28);
  const auto m = run_json({"info", maze->string(), "--json"});
  EXPECT_EQ(m["free_cells"], 131071);
  EXPECT_EQ(m["diameter_exact"], true);
  EXPECT_EQ(run_json({"info", leaf_map->string(), "--json"})["free_cells"], 8493);
  // The paper's leaf image reads to the map's world (docs/formats.md "The leaf").
  const auto leaf = run_json({"info", leaf_png->string(), "--json"});
  EXPECT_EQ(leaf["width"], 133);
  EXPECT_EQ(leaf["height"], 148);
  EXPECT_EQ(leaf["free_cells"], 8493);
  EXPECT_EQ(leaf["components"], 1);
  const auto big = run_json({"info", big_png->string(), "--json"});
  EXPECT_EQ(big["width"], 660);
  EXPECT_EQ(big["height"], 800);
  EXPECT_EQ(big["free_cells"], 203603);
  EXPECT_EQ(big["components"], 1);
}

}  // namespace
