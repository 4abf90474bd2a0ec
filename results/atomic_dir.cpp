// Atomic, durable writes (see atomic_dir.hpp): stage in this process's staging
// folder beside the target, fsync, rename; the staging folders of this process are
// tracked so that an exit or an interrupt removes them, and those of dead processes
// are recognised by their marker. An interrupt first closes staging, waits for the
// writing thread to stop, then removes the folders pass by pass, marker last.
#include "results/atomic_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include "common/error.hpp"
#include "results/result_target.hpp"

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

/// "dir/" -> "dir".
fs::path without_trailing_separator(const fs::path& p) {
  return p.has_filename() || !p.has_relative_path() ? p : p.parent_path();
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

/// Start time of a process (field 22 of /proc/<pid>/stat, clock ticks since boot),
/// empty if it does not run. With the pid it identifies a process across pid reuse.
std::string process_start_time(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return "";
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int k = 3; k <= 22 && (fields >> field); ++k)
    if (k == 22) return field;
  return "";
}

/// The staging folders this process created, and the lock that orders their removal
/// (interrupt, exit) against renames out of them. Never destroyed: an interrupt may
/// arrive while static objects are destroyed.
struct StagingRegistry {
  std::mutex mutex;
  std::vector<fs::path> folders;
  long pid = 0;
  std::atomic<bool> closed{false};  ///< an interrupt has begun (set with mutex held)
  std::mutex writer_mutex;          ///< orders writer_stopped and its waiters
  std::condition_variable writer_cv;
  bool writer_stopped = false;
  std::size_t tidied_after_interrupt = 0;  ///< folders the stopping writer removed itself
};

StagingRegistry& registry() {
  static auto* r = new StagingRegistry;
  return *r;
}

void remove_own_staging_at_exit() {
  remove_own_staging();
}

/// Refuses to stage or rename once an interrupt has begun. Call with the registry locked.
void check_not_interrupted() {
  if (registry().closed.load(std::memory_order_relaxed)) throw Interrupted();
}

std::string marker_text() {
  const long pid = ::getpid();
  nlohmann::json j = {{"fbvv_staging", 1},
                      {"pid", pid},
                      {"host", host_name()},
                      {"start_time", process_start_time(pid)}};
  return j.dump() + "\n";
}

/// The marker of a staging folder, if it is one: reserved name, marker a regular file
/// of the documented form.
std::optional<nlohmann::json> read_marker(const fs::path& folder) {
  if (!is_reserved_staging_name(folder.filename().string())) return std::nullopt;
  const fs::path marker = folder / staging_marker_name;
  const int fd = ::open(marker.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  char buf[4096];
  ssize_t n = -1;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) n = ::read(fd, buf, sizeof buf);
  ::close(fd);
  if (n <= 0) return std::nullopt;
  auto j = nlohmann::json::parse(std::string(buf, static_cast<std::size_t>(n)), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("pid") || !j["pid"].is_number_integer() ||
      !j.contains("host") || !j["host"].is_string() || !j.contains("start_time") ||
      !j["start_time"].is_string())
    return std::nullopt;
  // The pid in the name and in the marker agree.
  if (folder.filename().string() != ".fbvv-staging-" + std::to_string(j["pid"].get<long>()))
    return std::nullopt;
  return j;
}

/// A staging folder whose process ran on this host and runs no more.
bool is_stale_staging(const fs::path& folder) {
  const auto m = read_marker(folder);
  if (!m || (*m)["host"].get<std::string>() != host_name()) return false;
  const long pid = (*m)["pid"].get<long>();
  if (pid == ::getpid()) return false;
  if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM))
    return process_start_time(pid) != (*m)["start_time"].get<std::string>();  // pid reused
  return true;
}

/// This process's staging folder in `parent`, created (with its marker) if needed.
/// Call with the registry locked.
fs::path own_staging_folder(const fs::path& parent) {
  auto& reg = registry();
  if (reg.pid != ::getpid()) {  // a forked child: its parent's folders are not its own
    reg.folders.clear();
    reg.pid = ::getpid();
  }
  check_not_interrupted();
  const fs::path folder = parent / (".fbvv-staging-" + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(folder / staging_marker_name, ec))) return folder;
  remove_stale_staging(parent, false);
  fs::create_directories(folder, ec);
  if (ec) fail_io(folder, "create the staging folder", ec.value());
  write_file_durably(folder / staging_marker_name, marker_text());
  static const bool at_exit = std::atexit(remove_own_staging_at_exit) == 0;
  (void)at_exit;
  reg.folders.push_back(folder);
  return folder;
}

/// Removes this process's staging folder holding `staged` if only the marker is left.
/// Call with the registry locked.
void tidy_staging_folder(const fs::path& staged) {
  const fs::path folder = staged.parent_path();
  auto& reg = registry();
  const auto it = std::find(reg.folders.begin(), reg.folders.end(), folder);
  if (it == reg.folders.end()) return;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename() != staging_marker_name) return;
  if (ec) return;
  fs::remove(folder / staging_marker_name, ec);
  fs::remove(folder, ec);
  reg.folders.erase(it);
  if (reg.closed.load(std::memory_order_relaxed)) ++reg.tidied_after_interrupt;
}

void replace_locked(const fs::path& staged, const fs::path& t);

}  // namespace

bool is_reserved_staging_name(std::string_view file_name) {
  static const std::regex reserved(R"(\.fbvv-staging-[0-9]+)");
  return std::regex_match(file_name.begin(), file_name.end(), reserved);
}

fs::path staging_sibling(const fs::path& target) {
  const fs::path t = without_trailing_separator(target);
  const std::string name = t.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError("cannot write '" + target.string() + "': name a file or folder");
  if (is_reserved_staging_name(name))
    throw InputError("cannot write '" + target.string() + "': names of the form '" +
                     ".fbvv-staging-<digits>' are reserved for fbvv's staging folders");
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  std::error_code ec, ec_is_dir;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent, ec_is_dir))
    throw InputError("cannot create the folder '" + parent.string() + "': " +
                     (ec && ec != std::errc::file_exists ? ec.message()
                                                         : std::string("a part of the path is "
                                                                       "not a folder")));
  std::lock_guard lock(registry().mutex);
  return own_staging_folder(parent) / name;
}

fs::path make_staging_dir(const fs::path& target, const std::string& suffix) {
  const fs::path t = without_trailing_separator(target);
  const fs::path staged = staging_sibling(t.parent_path() / (t.filename().string() + suffix));
  std::error_code ec;
  fs::remove_all(staged, ec);
  fs::create_directory(staged, ec);
  if (ec) fail_io(staged, "create", ec.value());
  return staged;
}

bool is_incomplete_write_dir(const fs::path& p) {
  if (!is_reserved_staging_name(p.filename().string())) return false;
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(p / staging_marker_name, ec));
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
  const fs::path t = without_trailing_separator(target);
  std::error_code ec;
  fsync_dir(staged);
  // The lock keeps an interrupt from removing the staged folder halfway through the
  // rename: the target is then either the old, or the new complete result.
  std::lock_guard lock(registry().mutex);
  try {
    check_not_interrupted();
    replace_locked(staged, t);
  } catch (...) {
    fs::remove_all(staged, ec);  // a refused or failed write leaves no staging behind
    tidy_staging_folder(staged);
    throw;
  }
}

namespace {

void replace_locked(const fs::path& staged, const fs::path& t) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(staged, ec))) {
    std::string suite, case_id;
    const fs::path metrics = staged / "metrics.json";
    if (fs::is_regular_file(fs::symlink_status(metrics, ec))) {
      std::ifstream in(metrics, std::ios::binary);
      const auto j = nlohmann::json::parse(in, nullptr, false);
      if (j.is_object() && j.value("suite", nlohmann::json()).is_string() &&
          j.value("case", nlohmann::json()).is_string()) {
        suite = j["suite"].get<std::string>();
        case_id = j["case"].get<std::string>();
      }
    }
    if (auto why = why_not_replaceable(t, suite, case_id))
      throw InputError("refusing to replace '" + t.string() + "': " + *why);
    if (fs::exists(fs::symlink_status(t, ec))) {
      // rename(2) cannot replace a non-empty folder: remove the old result first. A kill
      // between the two steps leaves no result (never a partial one).
      fs::remove_all(t, ec);
      if (ec) throw InputError("cannot remove old '" + t.string() + "': " + ec.message());
    }
  } else if (fs::is_directory(fs::symlink_status(t, ec))) {
    throw InputError("cannot write the file '" + t.string() + "': it is a folder");
  }
  fs::rename(staged, t, ec);
  if (ec)
    throw InputError("cannot rename '" + staged.string() + "' to '" + t.string() +
                     "': " + ec.message());
  fsync_dir(t.has_parent_path() ? t.parent_path() : fs::path("."));
  tidy_staging_folder(staged);
}

}  // namespace

void discard_staged(const fs::path& staged) noexcept {
  std::error_code ec;
  std::lock_guard lock(registry().mutex);
  fs::remove_all(staged, ec);
  tidy_staging_folder(staged);
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path staged = staging_sibling(path);
  try {
    write_file_durably(staged, content);
    replace_with_staged(staged, path);
  } catch (...) {
    discard_staged(staged);
    throw;
  }
}

namespace {

/// Removes what is inside dir except the entry named `keep`, not following symbolic
/// links; entries that vanish meanwhile are fine. True if nothing failed (entries
/// created during the pass may remain: the caller repeats).
bool remove_contents(const fs::path& dir, const fs::path& keep) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return ec == std::errc::no_such_file_or_directory;
  bool clean = true;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    const fs::path p = it->path();
    if (!keep.empty() && p.filename() == keep) continue;
    std::error_code e;
    const auto st = fs::symlink_status(p, e);
    if (e) {
      clean = clean && e == std::errc::no_such_file_or_directory;
      continue;
    }
    if (st.type() == fs::file_type::directory) clean = remove_contents(p, {}) && clean;
    fs::remove(p, e);  // false without error if it has vanished
    clean = clean && !e;
  }
  return clean && !ec;
}

/// Removes one of this process's staging folders (see remove_own_staging). Call with
/// the registry locked. Empty string on success, else why it is left.
std::string remove_own_folder(const fs::path& folder,
                              std::chrono::steady_clock::time_point deadline) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec)) && !ec) return "";
  const auto m = read_marker(folder);
  if (!m || (*m)["pid"].get<long>() != ::getpid() ||
      (*m)["start_time"].get<std::string>() != process_start_time(::getpid()))
    return "its marker does not name this process (left alone)";
  const fs::path marker = folder / staging_marker_name;
  for (int passes = 0;;) {
    if (remove_contents(folder, staging_marker_name)) {
      // Only the marker is left: remove it, then the folder. An entry that appears
      // in between keeps the folder; the marker is written back and the pass repeats.
      fs::remove(marker, ec);
      if (fs::remove(folder, ec) || !fs::exists(fs::symlink_status(folder, ec))) return "";
      try {
        write_file_durably(marker, marker_text());
      } catch (const std::exception&) {
      }
    }
    if (std::chrono::steady_clock::now() >= deadline)
      return "it could not be emptied in time (entries kept appearing, or could not be "
             "removed)";
    if (++passes < 100)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

void begin_interrupt() noexcept {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);  // a staging or rename in progress completes first
  reg.closed.store(true, std::memory_order_relaxed);
}

bool interrupt_requested() noexcept {
  return registry().closed.load(std::memory_order_relaxed);
}

void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

void staged_writer_stopped() noexcept {
  auto& reg = registry();
  {
    std::lock_guard lock(reg.writer_mutex);
    reg.writer_stopped = true;
  }
  reg.writer_cv.notify_all();
}

bool wait_for_staged_writer(std::chrono::milliseconds limit) noexcept {
  auto& reg = registry();
  std::unique_lock lock(reg.writer_mutex);
  return reg.writer_cv.wait_for(lock, limit, [&] { return reg.writer_stopped; });
}

bool has_own_staging() noexcept {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  return reg.pid == ::getpid() && !reg.folders.empty();
}

StagingRemoval remove_own_staging(std::chrono::milliseconds keep_trying) noexcept {
  auto& reg = registry();
  std::lock_guard lock(reg.mutex);
  StagingRemoval out;
  if (reg.pid != ::getpid()) return out;
  out.removed = std::exchange(reg.tidied_after_interrupt, 0);
  const auto deadline = std::chrono::steady_clock::now() + keep_trying;
  for (const auto& folder : reg.folders) {
    try {
      const std::string why = remove_own_folder(folder, deadline);
      if (why.empty())
        ++out.removed;
      else
        out.left.push_back(folder.string() + ": " + why);
    } catch (const std::exception& e) {  // e.g. out of memory: report, go on
      out.left.push_back(folder.string() + ": " + e.what());
    }
  }
  reg.folders.clear();
  return out;
}

std::vector<fs::path> remove_stale_staging(const fs::path& dir, bool recursive) {
  std::vector<fs::path> stale;
  std::error_code ec;
  const auto consider = [&](const fs::path& p) {
    if (is_stale_staging(p)) stale.push_back(p);
  };
  if (!recursive) {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec) && !it->is_symlink(ec)) consider(it->path());
  } else {
    fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
    for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
      if (it->is_symlink(ec) || !it->is_directory(ec)) continue;
      if (is_reserved_staging_name(it->path().filename().string())) {
        it.disable_recursion_pending();
        consider(it->path());
      }
    }
  }
  std::vector<fs::path> removed;
  for (const auto& p : stale) {
    fs::remove_all(p, ec);
    if (!ec) removed.push_back(p);
  }
  return removed;
}

}  // namespace fbvv::results
