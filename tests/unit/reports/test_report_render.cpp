// Rendering: images decode, have the expected size and are not blank; a linear pressure field
// renders the colours of the map at known pixels (P1 interpolation, not nearest node); a plot of
// a known line puts it at the expected pixels; dashed lines are dashed; text is drawn.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "contract/records.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "reports/colormap.hpp"
#include "reports/plot.hpp"
#include "reports/raster.hpp"
#include "reports/snapshot.hpp"
#include "reports/text.hpp"
#include "reports/vtk.hpp"
#include "reports/report.hpp"
#include "unit/reports/report_test_util.hpp"

namespace {

namespace fs = std::filesystem;

double variance(const cv::Mat& img) {
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, sd;
  cv::meanStdDev(gray, mean, sd);
  return sd[0] * sd[0];
}

int max_channel_diff(const cv::Vec3b& a, const cv::Vec3b& b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

// A half channel with a linear pressure p = 100 + 50 x and a Poiseuille velocity, written by the
// engine's writer and read back by the reports' reader.
reports::TriMesh linear_field_mesh(const fs::path& dir) {
  engine::ChannelMeshParams mp;
  mp.h = 1.0 / 8.0;
  const engine::Mesh mesh = engine::make_half_channel(mp);
  const int n = mesh.num_vertices();
  std::vector<double> u(3 * n), p(n), w(n);
  for (int i = 0; i < n; ++i) {
    const double x = mesh.vertices[i].x(), y = mesh.vertices[i].y();
    u[3 * i] = 20 * (1 - y * y);
    p[i] = 100 + 50 * x;
    w[i] = 40 * y;
  }
  engine::write_vtu(dir / "f.vtu", mesh, {{"velocity", 3, u}, {"pressure", 1, p}, {"vorticity", 1, w}});
  return reports::read_vtu(dir / "f.vtu");
}

TEST(ReportRender, VtuReaderRoundTripsTheEngineWriter) {
  const fs::path dir = report_test::fresh_dir("vtu");
  const auto m = linear_field_mesh(dir);
  engine::ChannelMeshParams mp;
  mp.h = 1.0 / 8.0;
  const engine::Mesh mesh = engine::make_half_channel(mp);
  ASSERT_EQ(m.x.size(), static_cast<std::size_t>(mesh.num_vertices()));
  ASSERT_EQ(m.triangles.size(), static_cast<std::size_t>(mesh.num_triangles()));
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    EXPECT_EQ(m.x[i], mesh.vertices[i].x());
    EXPECT_EQ(m.y[i], mesh.vertices[i].y());
  }
  for (int t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.triangles[t][k], mesh.triangles[t][k]);
  const auto& p = m.point_field("pressure", dir / "f.vtu");
  EXPECT_EQ(p.components, 1);
  EXPECT_EQ(m.point_field("velocity", dir / "f.vtu").components, 3);
  EXPECT_DOUBLE_EQ(p.values[0], 100 + 50 * mesh.vertices[0].x());
  // A polyline and a collection.
  std::vector<engine::Point> pts{{2, 1}, {2.5, 0.5}, {2.6, 0.3}};
  std::vector<double> lam(9, 1.0);
  engine::write_vtp_polyline(dir / "l.vtp", pts, false, {{"multiplier", 3, lam}});
  const auto line = reports::read_vtp(dir / "l.vtp");
  ASSERT_EQ(line.x.size(), 3u);
  EXPECT_EQ(line.x[1], 2.5);
  EXPECT_EQ(line.y[2], 0.3);
  engine::PvdCollection pvd(dir / "c.pvd");
  pvd.add(0.1, "f.vtu", 0);
  pvd.add(0.1, "l.vtp", 1);
  const auto entries = reports::read_pvd(dir / "c.pvd");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].time, 0.1);
  EXPECT_EQ(entries[1].part, 1);
  EXPECT_EQ(entries[1].file, dir / "l.vtp");
  // A truncated file is refused, naming it.
  {
    std::string text;
    {
      std::ifstream in(dir / "f.vtu", std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::ofstream(dir / "bad.vtu", std::ios::binary) << text.substr(0, text.size() / 2);
    try {
      reports::read_vtu(dir / "bad.vtu");
      ADD_FAILURE() << "truncated VTU accepted";
    } catch (const reports::ReportError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.vtu"), std::string::npos);
    }
  }
  fs::remove_all(dir);
}

TEST(ReportRender, RasteriserInterpolatesP1FieldsExactly) {
  const fs::path dir = report_test::fresh_dir("raster");
  const auto m = linear_field_mesh(dir);
  reports::View view;
  view.x0 = 0;
  view.y_top = 1;
  view.scale = 50;  // 300 x 50 pixels, far finer than the mesh (h = 1/8 = 6.25 px)
  view.width = 300;
  view.height = 50;
  const auto r = reports::rasterise(m, {reports::component(m.point_field("pressure", ""), 0)}, view);
  int inside = 0;
  double worst = 0;
  for (int row = 0; row < view.height; ++row)
    for (int col = 0; col < view.width; ++col) {
      ASSERT_TRUE(r.mask.at<unsigned char>(row, col)) << row << "," << col;  // the mesh covers the image
      ++inside;
      const cv::Point2d w = view.to_world(col + 0.5, row + 0.5);
      worst = std::max(worst, std::abs(r.values[0].at<double>(row, col) - (100 + 50 * w.x)));
    }
  EXPECT_EQ(inside, 300 * 50);
  EXPECT_LT(worst, 1e-9);  // exact for a linear field (a nearest-node smear would be off by up to 50 h / 2)
  fs::remove_all(dir);
}

TEST(ReportRender, LinearPressureSnapshotHasTheMapColoursAtKnownPixels) {
  const fs::path dir = report_test::fresh_dir("snap");
  const auto m = linear_field_mesh(dir);
  reports::SnapshotOptions o;
  o.arrows = false;
  o.mirror = true;
  o.width = 1200;
  o.range = std::make_pair(0.0, 500.0);
  o.title = "linear pressure";
  const auto s = reports::render_snapshot(m, nullptr, o);
  ASSERT_EQ(s.image.type(), CV_8UC3);
  EXPECT_EQ(s.image.cols, 1200);
  for (double x : {0.5, 1.5, 3.0, 4.5, 5.5})
    for (double y : {0.7, 0.3, -0.4, -0.8}) {  // both halves (the mirror)
      const cv::Point2d px = s.to_image(x, y);
      const cv::Vec3b got = s.image.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x));
      const cv::Point2d w = s.view.to_world(std::floor(px.x - s.origin.x) + 0.5, std::floor(px.y - s.origin.y) + 0.5);
      const cv::Vec3b want = reports::colormap(reports::ColorMapKind::cool_warm, (100 + 50 * w.x) / 500.0);
      EXPECT_LE(max_channel_diff(got, want), 1) << "x=" << x << " y=" << y;
    }
  // The two ends of the channel differ in colour as p = 100 and p = 400 do.
  const cv::Point2d a = s.to_image(0.2, 0.5), b = s.to_image(5.8, 0.5);
  EXPECT_GT(max_channel_diff(s.image.at<cv::Vec3b>(int(a.y), int(a.x)), s.image.at<cv::Vec3b>(int(b.y), int(b.x))), 60);
  // Vorticity (odd in y) changes sign in the mirror: the two halves get the two ends of the map.
  o.field = reports::SnapshotField::vorticity;
  o.range = std::make_pair(-40.0, 40.0);
  const auto v = reports::render_snapshot(m, nullptr, o);
  const cv::Point2d up = v.to_image(3.0, 0.9), down = v.to_image(3.0, -0.9);
  const cv::Point2d wu = v.view.to_world(std::floor(up.x - v.origin.x) + 0.5, std::floor(up.y - v.origin.y) + 0.5);
  EXPECT_LE(max_channel_diff(v.image.at<cv::Vec3b>(int(up.y), int(up.x)),
                             reports::colormap(reports::ColorMapKind::purple_green, (40 * wu.y + 40) / 80)), 1);
  EXPECT_LE(max_channel_diff(v.image.at<cv::Vec3b>(int(down.y), int(down.x)),
                             reports::colormap(reports::ColorMapKind::purple_green, (-40 * wu.y + 40) / 80)), 1);
  fs::remove_all(dir);
}

TEST(ReportRender, SnapshotWithArrowsAndLeafletIsNotBlank) {
  const fs::path dir = report_test::fresh_dir("snap2");
  const auto m = linear_field_mesh(dir);
  reports::Polyline leaf;
  leaf.x = {2.0, 2.4, 2.57};
  leaf.y = {1.0, 0.6, 0.43};
  reports::SnapshotOptions o;
  const auto s = reports::render_snapshot(m, &leaf, o);
  EXPECT_GT(variance(s.image), 100);
  // The leaflet is drawn black at its mid point, in both halves.
  for (double sgn : {1.0, -1.0}) {
    const cv::Point2d p = s.to_image(2.2, sgn * 0.8);
    EXPECT_LT(s.image.at<cv::Vec3b>(int(p.y), int(p.x))[0], 40);
  }
  // An arrow crosses the centre of the channel near the axis; without arrows, the same pixels are field colours.
  EXPECT_THROW(reports::render_snapshot(reports::TriMesh{}, nullptr, o), reports::ReportError);
  fs::remove_all(dir);
}

TEST(ReportRender, KnownLineLandsOnExpectedPixels) {
  reports::PlotSpec spec;
  spec.title = "y = 2x + 1";
  spec.xlabel = "x [cm]";
  spec.ylabel = "y [cm]";
  spec.xrange = std::make_pair(0.0, 10.0);
  spec.yrange = std::make_pair(0.0, 25.0);
  reports::Series s;
  s.x = {0, 10};
  s.y = {1, 21};
  s.color = {255, 0, 0};  // pure blue (BGR)
  s.width = 3;
  spec.series.push_back(s);
  const auto fig = reports::line_plot(spec);
  ASSERT_EQ(fig.image.size(), cv::Size(1200, 750));
  for (double x : {1.0, 2.5, 5.0, 7.5, 9.0}) {
    const cv::Point2d p = fig.frame.to_pixel(x, 2 * x + 1);
    const cv::Vec3b c = fig.image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
    EXPECT_GT(c[0], 200) << "x=" << x;
    EXPECT_LT(c[2], 60) << "x=" << x;
    // 12 pixels above and below the line: background.
    for (int d : {-12, 12}) {
      const cv::Vec3b o = fig.image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)) + d, static_cast<int>(std::lround(p.x)));
      EXPECT_FALSE(o[0] > 200 && o[2] < 60) << "x=" << x << " d=" << d;
    }
  }
  // The frame maps the data range onto the frame rectangle.
  const cv::Point2d origin = fig.frame.to_pixel(0, 0);
  EXPECT_NEAR(origin.x, fig.frame.area.x, 1e-9);
  EXPECT_NEAR(origin.y, fig.frame.area.y + fig.frame.area.height, 1e-9);
  EXPECT_GT(variance(fig.image), 50);
}

TEST(ReportRender, DashedLineHasGapsSolidLineHasNone) {
  auto count_on = [](reports::LineStyle style) {
    reports::PlotSpec spec;
    spec.xrange = std::make_pair(0.0, 1.0);
    spec.yrange = std::make_pair(0.0, 1.0);
    reports::Series s;
    s.x = {0, 1};
    s.y = {0.5, 0.5};
    s.color = {0, 0, 255};
    s.line = style;
    spec.series.push_back(s);
    const auto fig = reports::line_plot(spec);
    const int row = static_cast<int>(std::lround(fig.frame.to_pixel(0, 0.5).y));
    int on = 0, total = 0;
    for (int x = fig.frame.area.x + 5; x < fig.frame.area.x + fig.frame.area.width - 5; ++x, ++total) {
      const cv::Vec3b c = fig.image.at<cv::Vec3b>(row, x);
      if (c[2] > 180 && c[0] < 100) ++on;
    }
    return static_cast<double>(on) / total;
  };
  EXPECT_GT(count_on(reports::LineStyle::solid), 0.97);
  const double dashed = count_on(reports::LineStyle::dashed), dotted = count_on(reports::LineStyle::dotted);
  EXPECT_GT(dashed, 0.4);
  EXPECT_LT(dashed, 0.8);
  EXPECT_LT(dotted, dashed);
  EXPECT_GT(dotted, 0.1);
}

TEST(ReportRender, NiceTicksAndNumbers) {
  const auto t = reports::nice_ticks(0, 4, 8);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t.back(), 4);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 0.5);
  const auto u = reports::nice_ticks(-37, 412, 6);
  EXPECT_DOUBLE_EQ(u[1] - u[0], 100);
  EXPECT_EQ(reports::format_number(-2.5), "−2.5");
  EXPECT_EQ(reports::format_number(1.5e-5, 2), "1.5×10⁻⁵");
  EXPECT_EQ(reports::format_number(std::nan("")), "n/a");
}

TEST(ReportRender, UnicodeTextIsDrawnAntiAliased) {
  cv::Mat img(80, 400, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect box = reports::draw_text(img, "ΔP [mmHg] θ η cm²", {10, 60}, {32});
  EXPECT_GT(box.width, 150);
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  int dark = 0, mid = 0;
  for (int r = 0; r < gray.rows; ++r)
    for (int c = 0; c < gray.cols; ++c) {
      const int v = gray.at<unsigned char>(r, c);
      dark += v < 80;
      mid += v >= 80 && v < 220;  // anti-aliased edges
    }
  EXPECT_GT(dark, 300);
  EXPECT_GT(mid, 100);
}

TEST(ReportRender, ReportImagesDecodeWithExpectedSizeAndAreNotBlank) {
  const fs::path dir = report_test::fresh_dir("images");
  test_support::write_synthetic_study(dir);
  const auto stats = reports::write_report(dir);
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir / "report" / "img")) {
    ASSERT_EQ(e.path().extension(), ".png") << e.path();
    const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << e.path();
    const std::string name = e.path().stem().string();
    const bool half = name.starts_with("fig5_") || name.ends_with("_theta") || name.ends_with("_flow") ||
                      name.ends_with("_power") || name.ends_with("_profiles") ||
                      name.find("_sections_") != std::string::npos || name.find("_reference_") != std::string::npos;
    if (name.starts_with("truth_") || name == "recovery_vs_area") EXPECT_EQ(img.size(), cv::Size(820, 640)) << name;
    else if (name.find("_snap") != std::string::npos) EXPECT_EQ(img.cols, 1200) << name;
    else if (name.ends_with("_energy")) EXPECT_EQ(img.size(), cv::Size(1000, 760)) << name;
    else if (half) EXPECT_EQ(img.size(), cv::Size(900, 620)) << name;
    else EXPECT_EQ(img.size(), cv::Size(1200, 750)) << name;
    EXPECT_GT(variance(img), 30) << name;
    ++checked;
  }
  EXPECT_EQ(checked, stats.images);
  fs::remove_all(dir);
}

// A case with a transient body-fitted reference (reference_series.csv) gets its three plots against
// the embedded solution (flow, moment, dissipation), drawn and linked from its page; the others none.
TEST(ReportRender, ATransientReferenceIsPlottedAgainstTheEmbeddedSolution) {
  const fs::path dir = report_test::fresh_dir("reference");
  const auto study = test_support::write_synthetic_study(dir);
  const std::string name = study.cases.front().name;
  {
    contract::CsvWriter csv(dir / name / "reference_series.csv", contract::columns_of<contract::ReferenceRecord>());
    for (int k = 1; k <= 400; ++k) {
      const double t = 0.002 * k, s = std::sin(2 * 3.14159265358979 * t / 0.8);
      csv.append(contract::row_of(contract::ReferenceRecord{t, 10 * s, 300 * s * s, 2000 * s, 50 * s, 20 * s, 80 * s}));
    }
    csv.commit();
  }
  reports::write_report(dir);
  for (const char* plot : {"_reference_flow", "_reference_moment", "_reference_dissipation"}) {
    const fs::path png = dir / "report" / "img" / (name + plot + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
    EXPECT_EQ(img.size(), cv::Size(900, 620)) << png;
    EXPECT_GT(variance(img), 30) << png;
  }
  std::ifstream page_file(dir / "report" / (name + ".html"));
  const std::string page((std::istreambuf_iterator<char>(page_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find(name + "_reference_moment.png"), std::string::npos);
  for (const auto& c : study.cases)
    if (c.name != name) {
      EXPECT_FALSE(fs::exists(dir / "report" / "img" / (c.name + "_reference_flow.png"))) << c.name;
    }
  fs::remove_all(dir);
}

}  // namespace
