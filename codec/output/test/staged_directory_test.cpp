#include "cpm/output/staged_directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;
using cpm::output::StagedDirectory;

namespace {

fs::path scratch(const std::string& name) {
  auto p = fs::temp_directory_path() / ("cpm-output-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

}  // namespace

TEST(StagedDirectory, FilesAppearOnlyAtCommitAndNothingElseIsLeft) {
  const auto dir = scratch("commit") / "a" / "b";
  {
    StagedDirectory st(dir, "test");
    st.write("one.csv", "1\n");
    st.write("two.json", "{}\n");
    EXPECT_FALSE(fs::exists(dir / "one.csv"));
    const auto files = st.commit();
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0], dir / "one.csv");
  }
  EXPECT_EQ(read(dir / "one.csv"), "1\n");
  EXPECT_EQ(read(dir / "two.json"), "{}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // no staging left
  fs::remove_all(scratch("commit"));
}

TEST(StagedDirectory, AFailedRunLeavesNoFileAndRemovesTheDirectoriesItMade) {
  const auto root = scratch("fail");
  const auto dir = root / "new" / "out";
  try {
    StagedDirectory st(dir, "test");
    st.write("one.csv", "1\n");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(root));
}

TEST(StagedDirectory, AnExistingDirectoryKeepsItsOtherFiles) {
  const auto dir = scratch("existing");
  fs::create_directories(dir);
  std::ofstream(dir / "mine.txt") << "keep";
  {
    StagedDirectory st(dir, "test");
    st.write("one.csv", "1\n");
  }  // not committed
  EXPECT_TRUE(fs::exists(dir / "mine.txt"));
  EXPECT_FALSE(fs::exists(dir / "one.csv"));
  fs::remove_all(dir);
}

TEST(StagedDirectory, AFileWhereTheDirectoryShouldBeIsAnErrorNamingIt) {
  const auto file = scratch("file");
  std::ofstream(file) << "x";
  try {
    StagedDirectory st(file, "irsu");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("irsu: " + file.string() + ": cannot create the output directory"),
              std::string::npos)
        << e.what();
  }
  fs::remove(file);
}

TEST(StagedDirectory, AFullDiskIsAWriteErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const auto dir = scratch("full");
  StagedDirectory st(dir, "test");
  // A file whose temporary path is /dev/full: the write reaches the device and fails.
  fs::create_symlink("/dev/full", st.staging() / "big.csv");
  try {
    st.write("big.csv", std::string(1 << 16, 'x'));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("big.csv: write failed: No space left on device"), std::string::npos)
        << e.what();
  }
}
