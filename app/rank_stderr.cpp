// Rank-prefixed stderr (rank_stderr.hpp): a pipe on fd 2 and a thread that copies its
// lines to the original stderr, each written with one write() so lines stay whole.
#include "app/rank_stderr.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>

namespace fbvv::app {
namespace {

std::atomic<RankPrefixedStderr*> active{nullptr};

void write_all(int fd, const std::string& text) noexcept {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

RankPrefixedStderr::RankPrefixedStderr(std::string prefix) : prefix_(std::move(prefix)) {
  int ends[2];
  std::fflush(stderr);
  if (::pipe2(ends, O_CLOEXEC) != 0) return;  // then stderr stays as it is
  original_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  if (original_ < 0 || ::dup2(ends[1], STDERR_FILENO) < 0) {
    ::close(ends[0]);
    ::close(ends[1]);
    if (original_ >= 0) ::close(original_);
    original_ = -1;
    return;
  }
  ::close(ends[1]);  // fd 2 is now the only write end
  read_end_ = ends[0];
  pump_ = std::thread([this] { pump(); });
  active.store(this);
}

RankPrefixedStderr::~RankPrefixedStderr() {
  stop();
  RankPrefixedStderr* self = this;
  active.compare_exchange_strong(self, nullptr);
}

void RankPrefixedStderr::stop() noexcept {
  if (original_ < 0) return;
  std::call_once(stopped_, [this] {
    std::fflush(stderr);
    ::dup2(original_, STDERR_FILENO);  // closes the pipe's write end: the pump sees its end
    if (pump_.joinable()) pump_.join();
    ::close(read_end_);
    ::close(original_);
  });
}

void RankPrefixedStderr::pump() noexcept {
  std::string pending;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(read_end_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buf, static_cast<std::size_t>(n));
    std::string out;
    std::size_t start = 0;
    for (std::size_t k = 0; k < pending.size(); ++k)
      if (pending[k] == '\n' || pending[k] == '\r') {
        const std::string line = pending.substr(start, k + 1 - start);
        if (line.size() > 1 && line.rfind(prefix_, 0) != 0) out += prefix_;
        out += line;
        start = k + 1;
      }
    pending.erase(0, start);
    write_all(original_, out);
  }
  if (!pending.empty())
    write_all(original_, (pending.rfind(prefix_, 0) == 0 ? "" : prefix_) + pending);
}

void stop_rank_prefixed_stderr() noexcept {
  if (RankPrefixedStderr* p = active.load()) p->stop();
}

}  // namespace fbvv::app
