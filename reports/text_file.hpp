// Writing a generated text file (page, script, plot data) of the report.
#pragma once
#include <filesystem>
#include <string>

namespace fbvv::report {

/// Writes content to path (replacing it); throws InputError naming the file on failure.
void write_text_file(const std::filesystem::path& path, const std::string& content);

}  // namespace fbvv::report
