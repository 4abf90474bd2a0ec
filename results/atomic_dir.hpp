// Atomic, durable writes of result folders and single files: everything is written
// into a temporary sibling ("<name>.tmp-<pid>") and renamed into place only when it
// is complete, so a killed process never leaves something that looks finished.
#pragma once
#include <filesystem>
#include <string>

namespace fbvv::results {

/// "<dir>.tmp-<pid>" beside dir: where an atomic write of dir is staged.
std::filesystem::path staging_sibling(const std::filesystem::path& target);

/// True for a staging folder or file ("*.tmp-<digits>") left by an unfinished write.
bool is_incomplete_write_dir(const std::filesystem::path& p);

/// Writes content to path and flushes it to disk (fsync). Throws InputError naming
/// the file when it cannot be written.
void write_file_durably(const std::filesystem::path& path, const std::string& content);

/// Replaces target (file or folder, if any) by staged, which must be a sibling.
void replace_with_staged(const std::filesystem::path& staged, const std::filesystem::path& target);

/// Atomically replaces the file at path by content (staged sibling + rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace fbvv::results
