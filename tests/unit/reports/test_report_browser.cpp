// A real browser: headless Chromium loads the report of the synthetic study from the file system
// and takes screenshots without errors (exit code 0, a non-blank image). On a case page the field
// snapshots are near the top, so the screenshot also shows that the PNGs load (saturated pixels
// of the colour map). Skipped only when chromium is not installed (CI installs it).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "reports/report.hpp"
#include "unit/reports/report_test_util.hpp"

namespace {

namespace fs = std::filesystem;

bool have_chromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

int screenshot(const fs::path& page, const fs::path& png, const fs::path& profile, const fs::path& log) {
  const std::string cmd = "timeout 180 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                          "--no-first-run --user-data-dir='" + profile.string() + "' --screenshot='" + png.string() +
                          "' --window-size=1280,2000 'file://" + page.string() + "' > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double gray_variance(const cv::Mat& img) {
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, sd;
  cv::meanStdDev(gray, mean, sd);
  return sd[0] * sd[0];
}

TEST(ReportBrowser, ChromiumRendersIndexAndCasePage) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed";
  const fs::path dir = report_test::fresh_dir("browser");
  test_support::write_synthetic_study(dir);
  reports::write_report(dir);
  const fs::path report = fs::canonical(dir / "report");
  for (const std::string page : {"index.html", "block_45.html", "block_60.html"}) {
    const fs::path png = dir / (page + ".png");
    const int rc = screenshot(report / page, png, dir / "profile", dir / (page + ".log"));
    ASSERT_EQ(rc, 0) << "chromium failed on " << page << ", see " << (dir / (page + ".log"));
    const cv::Mat shot = cv::imread(png.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(shot.empty()) << page;
    EXPECT_EQ(shot.cols, 1280) << page;
    EXPECT_GT(gray_variance(shot), 100) << page << " looks blank";
    if (page == "block_45.html") {
      cv::Mat hsv;
      cv::cvtColor(shot, hsv, cv::COLOR_BGR2HSV);
      int saturated = 0;
      for (int r = 0; r < hsv.rows; ++r)
        for (int c = 0; c < hsv.cols; ++c) saturated += hsv.at<cv::Vec3b>(r, c)[1] > 120 && hsv.at<cv::Vec3b>(r, c)[2] > 80;
      EXPECT_GT(saturated, 20000) << "the snapshot images do not appear in the screenshot";
    }
  }
  if (!std::getenv("AVS_KEEP_REPORT")) fs::remove_all(dir);
}

}  // namespace
