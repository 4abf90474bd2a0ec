// The bounded reader: regular files only (FIFOs and devices refused without waiting),
// size limits, and files of a folder only when they resolve inside it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <string>

#include "common/error.hpp"
#include "results/bounded_file_read.hpp"
#include "sample_result.hpp"

namespace fbvv::results {
namespace {

using testing::ScratchDir;
using testing::spit;
namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BoundedFileRead, ReadsARegularFileWithinTheLimit) {
  ScratchDir tmp;
  spit(tmp.path() / "a.txt", "hello");
  EXPECT_EQ(read_regular_file(tmp.path() / "a.txt", 5, "the file"), "hello");
  EXPECT_EQ(read_file_inside(tmp.path(), "a.txt", 5, "the file"), "hello");
}

TEST(BoundedFileRead, OneByteOverTheLimitIsRefusedNamingFileAndLimit) {
  ScratchDir tmp;
  spit(tmp.path() / "a.txt", "hello!");
  const std::string e = error_of([&] { read_regular_file(tmp.path() / "a.txt", 5, "the file"); });
  EXPECT_NE(e.find("a.txt"), std::string::npos) << e;
  EXPECT_NE(e.find("the limit is 5 bytes"), std::string::npos) << e;
}

TEST(BoundedFileRead, FifoFolderAndDeviceAreNotRegularFiles) {
  ScratchDir tmp;
  ASSERT_EQ(::mkfifo((tmp.path() / "pipe").c_str(), 0644), 0);
  fs::create_directory(tmp.path() / "dir");
  EXPECT_NE(error_of([&] { read_regular_file(tmp.path() / "pipe", 100, "x"); }).find("FIFO"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_regular_file(tmp.path() / "dir", 100, "x"); }).find("a folder"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_regular_file("/dev/zero", 100, "x"); }).find("a character device"),
            std::string::npos);
  EXPECT_NE(
      error_of([&] { read_regular_file(tmp.path() / "missing", 100, "x"); }).find("cannot read x"),
      std::string::npos);
}

TEST(BoundedFileRead, LinksInsideTheFolderAreFollowedLinksOutAreRefused) {
  ScratchDir tmp;
  fs::create_directories(tmp.path() / "case" / "series");
  spit(tmp.path() / "case" / "data.csv", "inside");
  spit(tmp.path() / "outside.csv", "outside");
  fs::create_symlink("../data.csv", tmp.path() / "case" / "series" / "in.csv");
  fs::create_symlink(tmp.path() / "outside.csv", tmp.path() / "case" / "series" / "out.csv");
  fs::create_symlink("/dev/zero", tmp.path() / "case" / "series" / "zero.csv");
  fs::create_symlink("nowhere", tmp.path() / "case" / "series" / "dangling.csv");
  const fs::path dir = tmp.path() / "case";
  EXPECT_EQ(read_file_inside(dir, "series/in.csv", 100, "x"), "inside");
  for (const char* name : {"series/out.csv", "series/zero.csv"}) {
    const std::string e = error_of([&] { read_file_inside(dir, name, 100, "x"); });
    EXPECT_NE(e.find("outside its folder"), std::string::npos) << e;
  }
  EXPECT_NE(error_of([&] {
              read_file_inside(dir, "series/dangling.csv", 100, "x");
            }).find("leads nowhere"),
            std::string::npos);
  // A file whose name starts like the folder's is not inside it.
  fs::create_directories(tmp.path() / "case-other");
  spit(tmp.path() / "case-other" / "f.csv", "sibling");
  fs::create_symlink("../../case-other/f.csv", tmp.path() / "case" / "series" / "sib.csv");
  EXPECT_NE(error_of([&] {
              read_file_inside(dir, "series/sib.csv", 100, "x");
            }).find("outside its folder"),
            std::string::npos);
}

}  // namespace
}  // namespace fbvv::results
