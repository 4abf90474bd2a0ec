// Atomic, durable writes of result folders and single files: everything is written
// into this process's staging folder beside the target ("<parent>/.fbvv-staging-<pid>/",
// holding a marker file that names the process) and renamed into place only when it
// is complete, so a killed process never leaves something that looks finished. The
// staging folders a process created are removed when it exits or is interrupted
// (SIGINT/SIGTERM, app/interrupt_cleanup.hpp); those of a killed process are
// recognised by name and marker and removed by a later write beside them or by
// `fbvv report`.
//
// An interrupt is ordered against the writers: begin_interrupt() closes staging (no
// new staged path, no rename out of one), the writing thread observes it (the run
// loop polls interrupt_requested()), unwinds and says so (staged_writer_stopped()),
// and only then are the staging folders removed (wait_for_staged_writer(), then
// remove_own_staging()). All staged writes of a command happen on its main thread.
#pragma once
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fbvv::results {

/// Name of the marker file inside a staging folder (JSON: pid, host, start time).
inline constexpr const char* staging_marker_name = ".fbvv-staging";

/// True for the reserved name of a staging folder, ".fbvv-staging-<digits>": no
/// result, case or file may be written under this name.
bool is_reserved_staging_name(std::string_view file_name);

/// Where an atomic write of target is staged: "<parent>/.fbvv-staging-<pid>/<name>".
/// Creates the parent and this process's staging folder (with its marker) if needed,
/// removing stale staging folders of dead processes found beside it. Throws InputError
/// if the parent cannot be created or the target's name is reserved.
std::filesystem::path staging_sibling(const std::filesystem::path& target);

/// staging_sibling(<target><suffix>), created as an empty folder (the suffix names a
/// part staged apart, e.g. ".snapshots" for the snapshots of a run).
std::filesystem::path make_staging_dir(const std::filesystem::path& target,
                                       const std::string& suffix = "");

/// True for a staging folder: reserved name and a marker file inside. Readers skip it.
bool is_incomplete_write_dir(const std::filesystem::path& p);

/// Writes content to path and flushes it to disk (fsync). Throws InputError naming
/// the file when it cannot be written.
void write_file_durably(const std::filesystem::path& path, const std::string& content);

/// Replaces target by staged (from staging_sibling(target) or of another target in the
/// same parent). A folder target is replaced only if it is absent, an empty folder, or
/// a previous result of the same suite and case as staged/metrics.json (see
/// result_target.hpp); anything else is refused with an InputError, never deleted.
void replace_with_staged(const std::filesystem::path& staged, const std::filesystem::path& target);

/// Removes a staged file or folder that will not be used (and its staging folder if
/// nothing else is staged there).
void discard_staged(const std::filesystem::path& staged) noexcept;

/// Atomically replaces the file at path by content (staged file + rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// Thrown by the staging calls (staging_sibling, make_staging_dir, replace_with_staged,
/// write_file_atomically) once an interrupt has begun, and by throw_if_interrupted():
/// the command stops writing and unwinds; what it staged is removed by the interrupt.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted: nothing more is written") {}
};

/// The first step of an interrupt (any thread): closes staging, so that no staging
/// folder is created and nothing is renamed out of one any more; a rename in progress
/// completes first (the result is then complete and kept).
void begin_interrupt() noexcept;

/// True once begin_interrupt() was called. Loops that write into staging poll it.
bool interrupt_requested() noexcept;

/// Throws Interrupted if an interrupt has begun (cheap: one atomic load).
void throw_if_interrupted();

/// Called by the writing thread once it has stopped after an interrupt (it has
/// unwound and writes nothing more: app/interrupt_cleanup.hpp, wait_if_interrupted).
void staged_writer_stopped() noexcept;

/// Waits until staged_writer_stopped() was called, at most `limit`; true if it was.
bool wait_for_staged_writer(std::chrono::milliseconds limit) noexcept;

/// True if this process has a staging folder (something may be staged in it). The
/// interrupt waits for the writer only then.
bool has_own_staging() noexcept;

/// What remove_own_staging did: folders removed (including those the stopping writer
/// removed itself after begin_interrupt, discarding what it had staged), and those left
/// (with the reason).
struct StagingRemoval {
  std::size_t removed = 0;
  std::vector<std::string> left;  ///< "<folder>: <why>"
};

/// Removes every staging folder this process created (and what is staged in them).
/// Safe to call from any thread; waits for a rename in progress. Robust against a
/// writer that is still running: passes repeat over the entries that appeared (or
/// vanished) meanwhile until the folder is gone or `keep_trying` has passed; the
/// marker is removed last (and written back if a new entry keeps the folder), so a
/// folder that cannot be removed keeps its marker and is recognised as stale once this
/// process has ended. A registered folder whose marker does not name this process is
/// not this process's and is left alone. Symbolic links are removed, never followed.
StagingRemoval remove_own_staging(
    std::chrono::milliseconds keep_trying = std::chrono::milliseconds(2000)) noexcept;

/// Stale staging folders in dir (or, with recursive, anywhere below it, not following
/// symbolic links): reserved name, marker naming this host and a process that no longer
/// runs. Removes them and returns their paths; errors leave a folder in place.
std::vector<std::filesystem::path> remove_stale_staging(const std::filesystem::path& dir,
                                                        bool recursive);

}  // namespace fbvv::results
