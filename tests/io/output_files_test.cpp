// io::staged_outputs and the path checks (reliability defect 5): files appear together under their final names only
// on commit(); a failed write names its file; an abandoned set leaves the old files and no temporary behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lvtraj/io/output_files.hpp"

namespace {

namespace fs = std::filesystem;
using lvtraj::io::output_error;
using lvtraj::io::staged_outputs;

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

class OutputFiles : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("lvtraj-output-files-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "a.csv") << "old a\n";
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(OutputFiles, NothingAppearsBeforeCommitAndEverythingAfter) {
  staged_outputs out;
  const auto a = out.write(dir / "a.csv", [](std::ostream& os) { os << "new a\n"; });
  const auto b = out.write(dir / "b.json", [](std::ostream& os) { os << "{}\n"; });
  EXPECT_EQ(read(dir / "a.csv"), "old a\n");
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  EXPECT_EQ(read(a), "new a\n") << "the data is readable at its temporary path (for plotting)";
  EXPECT_EQ(a.parent_path(), dir) << "temporaries live beside their file (rename stays on one file system)";
  out.commit();
  EXPECT_EQ(read(dir / "a.csv"), "new a\n");
  EXPECT_EQ(read(dir / "b.json"), "{}\n");
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(entries(dir), 2u);
}

TEST_F(OutputFiles, AnAbandonedSetLeavesTheOldFilesAndNoTemporary) {
  {
    staged_outputs out;
    out.write(dir / "a.csv", [](std::ostream& os) { os << "half"; });
    (void)out.stage(dir / "c.png");
    EXPECT_EQ(entries(dir), 3u);
  }  // destroyed without commit, as when an exception leaves the run
  EXPECT_EQ(read(dir / "a.csv"), "old a\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST_F(OutputFiles, AStreamErrorNamesTheFileAndIsNeverCommitted) {
  staged_outputs out;
  try {
    out.write("/dev/full", [](std::ostream& os) { os << std::string(1 << 16, 'x'); });
    FAIL() << "writing to /dev/full must throw";
  } catch (const output_error& e) {
    EXPECT_EQ(e.file(), "/dev/full");
    EXPECT_NE(std::string(e.what()).find("cannot write /dev/full: write failed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "a device is written in place, never renamed over";
}

TEST_F(OutputFiles, ANewFileGetsThePermissionsOfAPlainOpen) {
  const mode_t mask = ::umask(022);
  staged_outputs out;
  out.write(dir / "b.json", [](std::ostream& os) { os << "{}\n"; });
  out.commit();
  ::umask(mask);
  EXPECT_EQ(fs::status(dir / "b.json").permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

TEST_F(OutputFiles, ASymlinkKeepsPointingAtTheNewFile) {
  fs::create_symlink(dir / "a.csv", dir / "link.csv");
  staged_outputs out;
  out.write(dir / "link.csv", [](std::ostream& os) { os << "through the link\n"; });
  out.commit();
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read(dir / "a.csv"), "through the link\n");
}

TEST_F(OutputFiles, PathChecksNameThePath) {
  EXPECT_NO_THROW(lvtraj::io::require_writable_directory(dir / "new" / "deeper"));
  EXPECT_TRUE(fs::is_directory(dir / "new" / "deeper"));
  EXPECT_EQ(entries(dir / "new" / "deeper"), 0u) << "the write test leaves nothing behind";
  EXPECT_THROW(lvtraj::io::require_writable_directory(dir / "a.csv"), output_error);
  EXPECT_THROW(lvtraj::io::require_writable_directory("/proc"), output_error);
  EXPECT_NO_THROW(lvtraj::io::require_writable_file(dir / "b.json"));
  EXPECT_NO_THROW(lvtraj::io::require_writable_file("/dev/null"));
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  EXPECT_THROW(lvtraj::io::require_writable_file(dir), output_error);
  EXPECT_THROW(lvtraj::io::require_writable_file(dir / "missing" / "b.json"), output_error);
  try {
    lvtraj::io::require_writable_file("/proc/lvtraj.json");
    FAIL() << "/proc takes no new file";
  } catch (const output_error& e) {
    EXPECT_EQ(e.file(), "/proc/lvtraj.json");
  }
}

}  // namespace
