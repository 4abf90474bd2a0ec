// Unit tests: the rank prefix on stderr under mpirun (app/rank_stderr.hpp): every line
// written to fd 2, through stdio or write(2), reaches the original stderr with the prefix,
// a line already carrying it is not prefixed twice, a last line without its newline is
// still forwarded, and after stop() stderr is the original again.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/rank_stderr.hpp"

namespace fbvv::app {
namespace {

namespace fs = std::filesystem;

/// Points fd 2 at a file for the test's lifetime.
class CapturedStderr {
 public:
  explicit CapturedStderr(const fs::path& file) : file_(file) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  ~CapturedStderr() { restore(); }
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::string text() const {
    std::ifstream in(file_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  fs::path file_;
  int saved_ = -1;
};

TEST(RankPrefixedStderr, PrefixesEveryLineOnceAndForwardsTheRest) {
  const fs::path file = fs::temp_directory_path() / "fbvv-test-rank-stderr.txt";
  CapturedStderr captured(file);
  {
    RankPrefixedStderr prefixed("[rank 1/2] ");
    std::fprintf(stderr, "fbvv run a: 0.1/1 s\n");
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, "two\nlines\n", 10);
    std::fprintf(stderr, "[rank 1/2] already prefixed\n");
    std::fprintf(stderr, "\n");  // an empty line stays empty
    std::fprintf(stderr, "no newline at the end");
  }  // the destructor forwards what is left and restores fd 2
  std::fprintf(stderr, "after\n");
  captured.restore();
  EXPECT_EQ(captured.text(),
            "[rank 1/2] fbvv run a: 0.1/1 s\n[rank 1/2] two\n[rank 1/2] lines\n"
            "[rank 1/2] already prefixed\n\n[rank 1/2] no newline at the end"
            "after\n");
  fs::remove(file);
}

TEST(RankPrefixedStderr, StopIsIdempotentAndTheDestructorAfterItIsHarmless) {
  const fs::path file = fs::temp_directory_path() / "fbvv-test-rank-stderr-stop.txt";
  CapturedStderr captured(file);
  {
    RankPrefixedStderr prefixed("[rank 0/3] ");
    std::fprintf(stderr, "line\n");
    stop_rank_prefixed_stderr();  // as the interrupt cleanup does
    prefixed.stop();
    std::fprintf(stderr, "plain\n");
  }
  stop_rank_prefixed_stderr();  // none active: nothing happens
  captured.restore();
  EXPECT_EQ(captured.text(), "[rank 0/3] line\nplain\n");
  fs::remove(file);
}

}  // namespace
}  // namespace fbvv::app
