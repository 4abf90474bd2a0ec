// Bounded reading of result files (see bounded_file_read.hpp).
#include "results/bounded_file_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/error.hpp"

namespace fbvv::results {
namespace fs = std::filesystem;

namespace {

std::string kind_of_mode(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string quoted(const fs::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

std::string limit_text(std::uintmax_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

/// Every component of `inner` after those of `outer`: is inner inside outer?
bool is_inside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return i != inner.end();
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string file_kind(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return "missing or unreadable";
  return kind_of_mode(st.st_mode);
}

namespace {

/// Reads `file`, naming it `shown` in messages.
std::string read_checked(const fs::path& file, const fs::path& shown, std::uintmax_t max_bytes,
                         const std::string& what) {
  const std::string name = quoted(shown);
  // The type is checked before opening (opening a device may have effects), and again
  // on the open descriptor (the entry may have been replaced in between).
  struct stat before {};
  if (::stat(file.c_str(), &before) != 0)
    throw InputError("cannot read " + what + " " + name + ": " + std::strerror(errno));
  if (!S_ISREG(before.st_mode))
    throw InputError(what + " " + name + " is " + kind_of_mode(before.st_mode) +
                     ", not a regular file");
  // O_NONBLOCK: should a FIFO appear here after all, opening and reading it never waits.
  const Fd fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0)
    throw InputError("cannot read " + what + " " + name + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_ino != before.st_ino ||
      st.st_dev != before.st_dev)
    throw InputError(what + " " + name + " changed while it was opened (not a regular file)");
  auto too_large = [&](const std::string& size) {
    return InputError(what + " " + name + " is " + size + "; the limit is " +
                      limit_text(max_bytes));
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw too_large(std::to_string(st.st_size) + " bytes");
  std::string bytes;
  bytes.resize(static_cast<std::size_t>(st.st_size));
  std::size_t used = 0;
  while (true) {
    if (used == bytes.size()) {
      if (bytes.size() > max_bytes) throw too_large("more than " + limit_text(max_bytes));
      // The file may have grown since fstat: read on, in bounded steps.
      bytes.resize(std::min<std::uintmax_t>(bytes.size() + 65536, max_bytes + 1));
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + used, bytes.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError("cannot read " + what + " " + name + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  bytes.resize(used);
  if (used > max_bytes) throw too_large("more than " + limit_text(max_bytes));
  return bytes;
}

}  // namespace

std::string read_regular_file(const fs::path& file, std::uintmax_t max_bytes,
                              const std::string& what) {
  return read_checked(file, file, max_bytes, what);
}

std::string read_file_inside(const fs::path& folder, const fs::path& relative,
                             std::uintmax_t max_bytes, const std::string& what) {
  const fs::path file = folder / relative;
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) throw InputError("cannot read the folder " + quoted(folder) + ": " + ec.message());
  struct stat link {};
  if (::lstat(file.c_str(), &link) != 0)
    throw InputError("cannot read " + what + " " + quoted(file) + ": " + std::strerror(errno));
  const fs::path target = fs::canonical(file, ec);
  if (ec)
    throw InputError(what + " " + quoted(file) + " is a symbolic link that leads nowhere (" +
                     ec.message() + ")");
  if (!is_inside(target, root))
    throw InputError(what + " " + quoted(file) + " resolves to " + quoted(target) +
                     ", outside its folder " + quoted(root) +
                     " (a result may only refer to files inside its folder)");
  return read_checked(target, file, max_bytes, what);
}

}  // namespace fbvv::results
