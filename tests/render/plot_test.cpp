// Plot module: tick choice, PNG size and content read back with cairo, SVG/PDF output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "checkers/bound_checkers.hpp"
#include "checkers/bound_plot.hpp"
#include "image_check.hpp"
#include "temp_dir.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/plot.hpp"

namespace fs = std::filesystem;
using namespace tilt::render;
using tilt::render::test::Image;

namespace {
fs::path temp_file(const std::string& name) { return tilt::render::test::scratch_dir("tilt_render_test") / name; }
// Number of pixels close to colour c.
int count_color(const Image& img, const Rgb& c, int tol = 40) {
  int n = 0;
  for (auto p : img.pixels)
    if (std::abs(Image::r(p) - int(c.r * 255)) + std::abs(Image::g(p) - int(c.g * 255)) +
            std::abs(Image::b(p) - int(c.b * 255)) <=
        tol)
      ++n;
  return n;
}
}  // namespace

TEST(AxisTicks, LinearStepsAreNice) {
  auto t = axis_ticks(0, 100, false);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t.back(), 100);
  double step = t[1] - t[0];
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9);
  double mant = step / std::pow(10.0, std::floor(std::log10(step)));
  EXPECT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 2.5) < 1e-9 ||
              std::abs(mant - 5) < 1e-9)
      << step;
}

TEST(AxisTicks, LogTicksArePowersOfTen) {
  auto t = axis_ticks(0, 6, true);  // decades 10^0 .. 10^6
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(t[i], std::pow(10.0, double(i)));
  auto s = axis_ticks(1, 2, true);  // one decade: 10, 20, 50, 100
  EXPECT_EQ(s, (std::vector<double>{10, 20, 50, 100}));
}

TEST(TickLabel, ShortForms) {
  EXPECT_EQ(tick_label(0, false), "0");
  EXPECT_EQ(tick_label(2.5, false), "2.5");
  EXPECT_EQ(tick_label(15000, false), "15000");
  EXPECT_EQ(tick_label(1e6, true), "1e6");
  EXPECT_EQ(tick_label(0.0001, true), "1e-4");
}

TEST(Plot, PngHasSizeAndSeriesColour) {
  Plot p(400, 300);
  p.set_title("test");
  p.set_x_label("x");
  p.set_y_label("y");
  std::vector<double> xs, ys;
  for (int i = 0; i <= 50; ++i) {
    xs.push_back(i);
    ys.push_back(i * i);
  }
  auto& s = p.add_series("squares", xs, ys, SeriesStyle::LineMarkers);
  s.color = rgb_hex(0xff0000);
  auto path = temp_file("plot.png");
  p.save(path.string());
  Image img = test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  EXPECT_GT(count_color(img, rgb_hex(0xff0000)), 200);  // the curve and markers are there
  // The top-left corner is page background (white).
  EXPECT_EQ(img.at(1, 1) & 0xffffff, 0xffffffu);
  // The curve rises: red pixels in the right half lie higher (smaller y) on average.
  double left_y = 0, right_y = 0;
  int nl = 0, nr = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto px = img.at(x, y);
      if (Image::r(px) > 200 && Image::g(px) < 60 && Image::b(px) < 60) {
        if (x < img.width / 2) left_y += y, ++nl;
        else right_y += y, ++nr;
      }
    }
  ASSERT_GT(nl, 0);
  ASSERT_GT(nr, 0);
  EXPECT_LT(right_y / nr, left_y / nl);
}

TEST(Plot, LogLogSkipsNonPositiveAndWritesSvgAndPdf) {
  Plot p;
  p.set_log_x();
  p.set_log_y();
  p.add_series("n^3", {0, 1, 10, 100, 1000}, {-1, 1, 1e3, 1e6, 1e9}, SeriesStyle::Dashed);
  p.add_series("data", {2, 20, 200}, {5, 4000, 3e6}, SeriesStyle::Scatter);
  p.set_x_tick_labels({});
  auto svg = temp_file("plot.svg");
  p.save(svg.string());
  std::string text = test::slurp(svg.string());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(test::xml_problem(text), "");
  EXPECT_NE(text.find("<svg"), std::string::npos);
  auto pdf = temp_file("plot.pdf");
  p.save(pdf.string());
  EXPECT_EQ(test::slurp(pdf.string()).substr(0, 5), "%PDF-");
}

TEST(Plot, BadExtensionAndUnwritablePathAreInputErrors) {
  Plot p;
  p.add_series("a", {1, 2}, {1, 2});
  EXPECT_THROW(p.save(temp_file("plot.gif").string()), tilt::InputError);
  EXPECT_THROW(p.save("/nonexistent-dir/x/plot.png"), tilt::InputError);
  EXPECT_THROW(p.add_series("b", {1}, {1, 2}), std::invalid_argument);
}

// Columns [x0, x1) hold only page background (white) in every row.
bool white_columns(const Image& img, int x0, int x1) {
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x)
      if ((img.at(x, y) & 0xffffff) != 0xffffffu) return false;
  return true;
}

// `check bounds --plot`: the longest checker title (Theorem 4 with its bound in words, wider
// than the 720-unit plot at 14 units) wraps instead of running off both sides.
TEST(Plot, BoundCheckerTitleFitsTheCanvas) {
  tilt::checkers::SweepOptions o;
  o.quick = true;
  o.seeds = 1;
  o.checkers = {"theorem4_sticky"};
  o.families = {"square"};
  o.min_size = 3;
  o.max_size = 4;
  auto reports = tilt::checkers::check_bounds(o);
  ASSERT_EQ(reports.size(), 1u);
  ASSERT_FALSE(reports[0].runs.empty());
  auto path = temp_file("bound_title.png");
  tilt::checkers::plot_report(reports[0], path.string());
  Image img = test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  EXPECT_TRUE(white_columns(img, 0, 4)) << "ink at the left edge: the title is clipped";
  EXPECT_TRUE(white_columns(img, img.width - 4, img.width)) << "ink at the right edge: the title is clipped";
  // The title is drawn: dark (bold text) pixels in the band above the plotting frame.
  int ink = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < img.width; ++x)
      if (Image::r(img.at(x, y)) < 100) ++ink;
  EXPECT_GT(ink, 200);
}

// A title of one word wider than the plot shrinks to fit instead of being clipped.
TEST(Plot, OverlongTitleWordShrinks) {
  Plot p(300, 200);
  p.set_title(std::string(30, 'W'));  // about 435 units wide at 14 units
  p.add_series("a", {1, 2}, {1, 2});
  auto path = temp_file("long_word.png");
  p.save(path.string());
  Image img = test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  EXPECT_TRUE(white_columns(img, 0, 4));
  EXPECT_TRUE(white_columns(img, img.width - 4, img.width));
}

TEST(Plot, EmptyPlotStillDraws) {
  Plot p(200, 150);
  auto path = temp_file("empty.png");
  p.save(path.string());
  Image img = test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  EXPECT_EQ(img.width, 200);
}

TEST(XmlCheck, CatchesBrokenDocuments) {
  EXPECT_EQ(test::xml_problem("<a><b/></a>"), "");
  EXPECT_NE(test::xml_problem("<a><b></a>"), "");
  EXPECT_NE(test::xml_problem("<a x=1></a>"), "");
  EXPECT_NE(test::xml_problem("<a></a><b></b>"), "");
}
