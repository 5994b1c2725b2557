// The HTML report of the synthetic study: pages exist, every referenced file exists, strings from
// the inputs are escaped, a failed case gets a page saying why, missing/malformed inputs throw
// ReportError naming the file; the generation time is measured.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "reports/report.hpp"
#include "unit/reports/report_test_util.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One report generation for all the checks below (ctest runs each TEST in its own process, and
// generating the report is the expensive part).
TEST(ReportHtml, SyntheticStudy) {
  const fs::path dir_value = report_test::fresh_dir("html");
  const fs::path* dir_ = &dir_value;
  test_support::write_synthetic_study(*dir_);
  const auto t0 = std::chrono::steady_clock::now();
  const reports::ReportStats stats_ = reports::write_report(*dir_);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("report of the synthetic study: %d pages, %d images, %.2f s (wall %.2f s)\n", stats_.pages,
              stats_.images, stats_.seconds, wall);
  {
    SCOPED_TRACE("WritesIndexAndOnePagePerCase");
    const fs::path r = *dir_ / "report";
    EXPECT_TRUE(fs::exists(r / "index.html"));
    for (const char* c : {"block_10", "block_20", "block_45", "block_60"}) EXPECT_TRUE(fs::exists(r / (std::string(c) + ".html"))) << c;
    EXPECT_EQ(stats_.pages, 5);
    EXPECT_GT(stats_.images, 20);
    EXPECT_GT(stats_.seconds, 0);
    // No temporary file is left behind (atomic writes).
    for (const auto& e : fs::recursive_directory_iterator(r))
      EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  {
    SCOPED_TRACE("EveryReferencedFileExists");
    const fs::path r = *dir_ / "report";
    static const std::regex ref(R"re((?:src|href)="([^"]*)")re");
    std::set<std::string> pages{"index.html"};
    std::set<std::string> checked;
    int images = 0;
    for (const auto& e : fs::directory_iterator(r))
      if (e.path().extension() == ".html") pages.insert(e.path().filename().string());
    for (const auto& p : pages) {
      const std::string html = slurp(r / p);
      for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it) {
        std::string target = (*it)[1].str();
        if (target.rfind('#', 0) == 0) continue;
        EXPECT_EQ(target.find("://"), std::string::npos) << p << " references a network resource: " << target;
        EXPECT_FALSE(fs::path(target).is_absolute()) << p << ": " << target;
        const auto hash = target.find('#');
        if (hash != std::string::npos) target = target.substr(0, hash);
        EXPECT_TRUE(fs::exists(r / target)) << p << " references a missing file: " << target;
        if (target.ends_with(".png")) ++images;
        checked.insert(target);
      }
    }
    EXPECT_GT(images, 20);
    EXPECT_TRUE(checked.count("block_60.html"));  // the failed case is linked
  }
  {
    SCOPED_TRACE("InputStringsAreEscaped");
    const std::string index = slurp(*dir_ / "report" / "index.html");
    EXPECT_EQ(index.find("<script>"), std::string::npos);
    EXPECT_NE(index.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    EXPECT_NE(index.find("&quot;quotes&quot;"), std::string::npos);
    EXPECT_NE(index.find("synthetic &lt;grades&gt;.json"), std::string::npos);  // protocol file name
    const std::string c10 = slurp(*dir_ / "report" / "block_10.html");
    EXPECT_NE(c10.find("5% &lt;tolerance&gt;"), std::string::npos);  // a quality warning
    for (const auto& e : fs::directory_iterator(*dir_ / "report")) {
      if (e.path().extension() == ".html") {
        EXPECT_EQ(slurp(e.path()).find("<script"), std::string::npos) << e.path();
      }
    }
  }
  {
    SCOPED_TRACE("IndexShowsVerdictsFlagsAndTheScaleNote");
    const std::string index = slurp(*dir_ / "report" / "index.html");
    EXPECT_NE(index.find("Ranking guard: FAILED"), std::string::npos);
    EXPECT_NE(index.find("block_20 &gt; block_45"), std::string::npos);  // broken pair
    // The severity reason comes from the data.
    EXPECT_NE(index.find("clinical thresholds (mmHg, cm^2) do not apply at this scale"), std::string::npos);
    EXPECT_NE(index.find("not periodic"), std::string::npos);  // a warning, highlighted
    EXPECT_NE(index.find("class=\"warn\"><ul class=\"flags\">"), std::string::npos);
    for (const char* key : {"el_true", "tpg_catheter_mean", "eoa_gorlin_net", "elco", "ejection_flow_mean"})
      EXPECT_NE(index.find(std::string("<code>") + key + "</code>"), std::string::npos) << key;
    EXPECT_NE(index.find("dyn/cm²"), std::string::npos);
    EXPECT_NE(index.find("mmHg"), std::string::npos);
    EXPECT_NE(index.find("name=\"viewport\""), std::string::npos);
    // The error bars of the companion runs beside their values in the table of indices.
    EXPECT_NE(index.find("<small>± 2.5</small>"), std::string::npos);    // el_true of block_10
    EXPECT_NE(index.find("<small>± 0.0625</small>"), std::string::npos);  // eoa_doppler
    // The mesh ladders across the cases: elco oscillates (flagged), el_true converges at p = 1.
    EXPECT_NE(index.find("<a href=\"#convergence\">Mesh convergence</a>"), std::string::npos);
    EXPECT_NE(index.find("class=\"num\">monotone, p = 1<br>"), std::string::npos);
    EXPECT_NE(index.find("class=\"num warn\">oscillatory<br>±60 %"), std::string::npos);
  }
  {
    SCOPED_TRACE("FailedCasePageSaysWhy");
    const std::string page = slurp(*dir_ / "report" / "block_60.html");
    EXPECT_NE(page.find("This case is failed"), std::string::npos);
    EXPECT_NE(page.find("coupling did not converge at t = 1.234 s"), std::string::npos);
    EXPECT_NE(page.find("&lt;b&gt;"), std::string::npos);  // escaped
    EXPECT_NE(page.find("href=\"index.html\""), std::string::npos);
  }
  {
    SCOPED_TRACE("CasePageLinksBackAndHasItsFigures");
    const std::string page = slurp(*dir_ / "report" / "block_45.html");
    EXPECT_NE(page.find("href=\"index.html\""), std::string::npos);
    EXPECT_NE(page.find("img/block_45_snap0_p.png"), std::string::npos);
    EXPECT_NE(page.find("img/block_45_snap0_w.png"), std::string::npos);
    EXPECT_NE(page.find("img/block_45_energy.png"), std::string::npos);
    EXPECT_NE(page.find("img/block_45_axis.png"), std::string::npos);
    // The mesh ladder: its section, its figure (written), the observed order and Richardson's value.
    EXPECT_NE(page.find("id=\"convergence\""), std::string::npos);
    EXPECT_NE(page.find("img/block_45_mesh_ladder.png"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(*dir_ / "report" / "img" / "block_45_mesh_ladder.png"));
    EXPECT_NE(page.find("<td>monotone</td>"), std::string::npos);
    EXPECT_NE(page.find("<td>oscillatory</td>"), std::string::npos);
    const std::string index = slurp(*dir_ / "report" / "index.html");
    EXPECT_NE(index.find("href=\"block_45.html\""), std::string::npos);
  }
  {
    SCOPED_TRACE("PressureRecoveryAgainstTheAreaRatioWithGarciasCurve");
    const std::string index = slurp(*dir_ / "report" / "index.html");
    EXPECT_NE(index.find("img/recovery_vs_area.png"), std::string::npos);
    EXPECT_NE(index.find("Garcia&#39;s theory r (1 − r)"), std::string::npos);
    const cv::Mat image = cv::imread((*dir_ / "report" / "img" / "recovery_vs_area.png").string());
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(image.cols, 820);  // a study of single cases: no sweep legend on the right
    // Few cases: the grouped bars are drawn (they are left out above reports::kMaxBarCases).
    EXPECT_NE(index.find("img/eoa.png"), std::string::npos);
    EXPECT_EQ(index.find("grouped bars of the estimates are drawn for at most"), std::string::npos);
  }
  if (!std::getenv("AVS_KEEP_REPORT")) fs::remove_all(*dir_);
}

TEST(ReportRebuild, RebuildReplacesTheOldReportExactly) {
  const fs::path dir = report_test::fresh_dir("rebuild");
  test_support::write_synthetic_study(dir);
  const auto first = reports::write_report(dir);
  std::ofstream(dir / "report" / "img" / "stale_case_snap0_p.png") << "old";
  std::ofstream(dir / "report" / "stale_case.html") << "old";
  const auto second = reports::write_report(dir);  // `study report <output>`: from the files alone
  EXPECT_EQ(first.images, second.images);
  EXPECT_EQ(first.pages, second.pages);
  EXPECT_FALSE(fs::exists(dir / "report" / "img" / "stale_case_snap0_p.png"));
  EXPECT_FALSE(fs::exists(dir / "report" / "stale_case.html"));
  EXPECT_TRUE(fs::exists(dir / "report" / "index.html"));
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "report" / "img")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, second.images);
  fs::remove_all(dir);
}

// The report at the size of the default study (3 cases, h = 1/32, 4000 steps, 3 snapshots each):
// run by hand with --gtest_also_run_disabled_tests to record the generation time (docs/reports.md).
TEST(ReportTiming, DISABLED_DefaultStudySize) {
  const fs::path dir = report_test::fresh_dir("timing");
  test_support::write_synthetic_study(dir, {1.0 / 32.0, 4000});
  const auto stats = reports::write_report(dir);
  std::printf("default-size report: %d pages, %d images, %.2f s\n", stats.pages, stats.images, stats.seconds);
  fs::remove_all(dir);
}

// The snapshots illustrate a case; its numbers do not depend on them. A complete case folder
// without fields.pvd (assembled from other runs) or with a listed file removed gets a note on its
// page, and the report is written (it used to fail as a whole).
TEST(ReportHtml, MissingSnapshotsAreANoteOnTheCasePageNotAFailedReport) {
  const fs::path dir = report_test::fresh_dir("missing_snapshots");
  test_support::write_synthetic_study(dir);
  fs::remove(dir / "block_20" / "fields.pvd");
  const std::string pvd = slurp(dir / "block_10" / "fields.pvd");
  std::smatch listed;
  ASSERT_TRUE(std::regex_search(pvd, listed, std::regex("file=\"([^\"]+)\""))) << pvd;
  ASSERT_TRUE(fs::remove(dir / "block_10" / listed[1].str()));
  ASSERT_NO_THROW(reports::write_report(dir));
  const std::string no_pvd = slurp(dir / "report" / "block_20.html");
  EXPECT_NE(no_pvd.find("has no fields.pvd"), std::string::npos);
  const std::string one_missing = slurp(dir / "report" / "block_10.html");
  EXPECT_NE(one_missing.find("fields.pvd lists 1 file that the case folder does not hold (" +
                             fs::path(listed[1].str()).string() + "): those snapshots, or their leaflet, are not shown"),
            std::string::npos);
  EXPECT_NE(one_missing.find("<h3>t = "), std::string::npos);  // the other snapshots still shown
  EXPECT_EQ(slurp(dir / "report" / "block_45.html").find("fields.pvd lists"), std::string::npos);
  // The study page says which cases lack snapshots, and only those.
  const std::string index = slurp(dir / "report" / "index.html");
  const auto note = index.find("Field snapshots missing, so not all shown, for: ");
  ASSERT_NE(note, std::string::npos);
  const std::string line = index.substr(note, index.find("</div>", note) - note);
  EXPECT_NE(line.find("block_10.html"), std::string::npos) << line;
  EXPECT_NE(line.find("block_20.html"), std::string::npos) << line;
  EXPECT_EQ(line.find("block_45"), std::string::npos) << line;
  fs::remove_all(dir);
}

TEST(ReportErrors, MissingOrMalformedInputNamesTheFile) {
  const fs::path dir = report_test::fresh_dir("errors");
  test_support::write_synthetic_study(dir);
  {
    fs::rename(dir / "block_20" / "axis.csv", dir / "block_20" / "axis.csv.bak");
    try {
      reports::write_report(dir);
      ADD_FAILURE() << "no error for a missing axis.csv";
    } catch (const reports::ReportError& e) {
      EXPECT_NE(std::string(e.what()).find("block_20/axis.csv"), std::string::npos) << e.what();
    }
    fs::rename(dir / "block_20" / "axis.csv.bak", dir / "block_20" / "axis.csv");
  }
  {
    std::ofstream(dir / "block_10" / "indices.json") << "{\"schema_version\": 1, \"case\": ";
    try {
      reports::write_report(dir);
      ADD_FAILURE() << "no error for a truncated indices.json";
    } catch (const reports::ReportError& e) {
      EXPECT_NE(std::string(e.what()).find("block_10/indices.json"), std::string::npos) << e.what();
    }
  }
  {
    std::ofstream(dir / "summary.json") << "{\"schema_version\": 2}";
    EXPECT_THROW(reports::write_report(dir), reports::ReportError);
  }
  fs::remove_all(dir);
}

}  // namespace
