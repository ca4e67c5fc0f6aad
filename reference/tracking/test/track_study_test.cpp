// run_track_study: the three files, their headers and agreement with the summary; errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cpm/reference/track_study.hpp"

using namespace cpm::reference;
namespace fs = std::filesystem;

namespace {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        fs::temp_directory_path() / ("cpm-tracking-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST(TrackStudy, WritesTheThreeFilesWithTheirHeadersAndTheSummaryAgrees) {
  TempDir tmp;
  const fs::path out = tmp.path() / "new" / "dir";  // created if missing
  const auto s = run_track_study({"vo-ma-2006", 1, out});
  EXPECT_EQ(entries(out), (std::set<std::string>{"truth.csv", "estimates.csv", "ospa.csv"}));  // no temporaries
  const auto truth = lines(out / "truth.csv"), est = lines(out / "estimates.csv"), os = lines(out / "ospa.csv");
  ASSERT_FALSE(truth.empty());
  ASSERT_FALSE(est.empty());
  ASSERT_FALSE(os.empty());
  EXPECT_EQ(truth[0], "t,id,x,y");
  EXPECT_EQ(est[0], "t,label,x,y");
  EXPECT_EQ(os[0], "t,ospa,cardinality_truth,cardinality_estimate");
  EXPECT_EQ(s.steps, 100u);
  ASSERT_EQ(os.size(), 101u);
  EXPECT_EQ(est.size(), s.estimates + 1);
  EXPECT_EQ(split(truth[1]), (std::vector<std::string>{"1", "1", "250.000", "250.000"}));
  // The summary is the mean of the file's rows; the cardinalities match the other two files.
  double sum = 0, abs_card = 0;
  std::size_t truth_rows = 0, est_rows = 0;
  for (std::size_t i = 1; i < os.size(); ++i) {
    const auto f = split(os[i]);
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(std::stod(f[0]), static_cast<double>(i));  // t in s, T = 1 s
    sum += std::stod(f[1]);
    truth_rows += std::stoul(f[2]);
    est_rows += std::stoul(f[3]);
    abs_card += std::abs(std::stod(f[3]) - std::stod(f[2]));
  }
  EXPECT_NEAR(sum / 100, s.mean_ospa, 1e-4);
  EXPECT_NEAR(abs_card / 100, s.mean_abs_cardinality_error, 1e-12);
  EXPECT_EQ(truth_rows, truth.size() - 1);
  EXPECT_EQ(est_rows, est.size() - 1);
  std::set<std::string> labels;
  for (std::size_t i = 1; i < est.size(); ++i) labels.insert(split(est[i])[1]);
  EXPECT_EQ(labels.size(), s.labels);
  EXPECT_EQ(s.ospa_c, 100.0);
  EXPECT_EQ(s.ospa_p, 1.0);
  // The same seed writes the same files.
  const fs::path again = tmp.path() / "again";
  run_track_study({"vo-ma-2006", 1, again});
  EXPECT_EQ(lines(again / "estimates.csv"), est);
}

TEST(TrackStudy, UnknownScenarioThrowsListingTheKnownOnes) {
  TempDir tmp;
  try {
    run_track_study({"vo-ma-2007", 1, tmp.path()});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vo-ma-2007"), std::string::npos) << what;
    EXPECT_NE(what.find("vo-ma-2006"), std::string::npos) << what;
    EXPECT_NE(what.find("crossing"), std::string::npos) << what;
  }
  EXPECT_TRUE(entries(tmp.path()).empty());
}

TEST(TrackStudy, UnwritableOutputThrowsNamingThePathAndLeavesNothing) {
  TempDir tmp;
  // A regular file where a directory of the path should be: even root cannot create it.
  const fs::path file = tmp.path() / "a-file";
  std::ofstream(file) << "x";
  const fs::path out = file / "study";
  try {
    run_track_study({"vo-ma-2006", 1, out});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"a-file"}));
}

TEST(TrackStudy, AFailedRenameRemovesEveryFileOfTheRun) {
  TempDir tmp;
  // ospa.csv is a non-empty directory: the last rename fails after the first two succeeded.
  fs::create_directories(tmp.path() / "ospa.csv" / "keep");
  EXPECT_THROW(run_track_study({"vo-ma-2006", 1, tmp.path()}), std::runtime_error);
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"ospa.csv"}));
  EXPECT_TRUE(fs::is_directory(tmp.path() / "ospa.csv" / "keep"));
}

TEST(TrackStudy, ScenarioList) {
  EXPECT_EQ(track_study_scenarios(), (std::vector<std::string>{"crossing", "vo-ma-2006"}));
}
