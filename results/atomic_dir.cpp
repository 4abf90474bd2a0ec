// Atomic, durable writes (see atomic_dir.hpp): stage in a sibling, fsync, rename.
#include "results/atomic_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <regex>
#include <system_error>

#include "solver/core/error.hpp"

namespace fbvv::results {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_io(const fs::path& p, const std::string& what, int err) {
  throw InputError("cannot " + what + " '" + p.string() + "': " + std::strerror(err));
}

void fsync_dir(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself is what makes the write atomic
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

fs::path staging_sibling(const fs::path& target) {
  fs::path t = target;
  if (!t.has_filename()) t = t.parent_path();  // "dir/" -> "dir"
  return t.parent_path() / (t.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

bool is_incomplete_write_dir(const fs::path& p) {
  static const std::regex staged(R"(.*\.tmp-[0-9]+)");
  return std::regex_match(p.filename().string(), staged);
}

void write_file_durably(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io(path, "create", errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail_io(path, "write", err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail_io(path, "flush", err);
  }
  if (::close(fd) != 0) fail_io(path, "close", errno);
}

void replace_with_staged(const fs::path& staged, const fs::path& target) {
  fs::path t = target;
  if (!t.has_filename()) t = t.parent_path();
  std::error_code ec;
  fsync_dir(staged);
  if (fs::is_directory(staged, ec) && fs::exists(fs::symlink_status(t, ec))) {
    // rename(2) cannot replace a non-empty folder: remove the old result first. A kill
    // between the two steps leaves no result (never a partial one).
    fs::remove_all(t, ec);
    if (ec) throw InputError("cannot remove old '" + t.string() + "': " + ec.message());
  }
  fs::rename(staged, t, ec);
  if (ec)
    throw InputError("cannot rename '" + staged.string() + "' to '" + t.string() +
                     "': " + ec.message());
  fsync_dir(t.parent_path());
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path staged = staging_sibling(path);
  try {
    write_file_durably(staged, content);
    replace_with_staged(staged, path);
  } catch (...) {
    fs::remove(staged, ec);
    throw;
  }
}

}  // namespace fbvv::results
