// Writing a generated text file of the report (see text_file.hpp).
#include "reports/text_file.hpp"

#include <fstream>

#include "common/error.hpp"

namespace fbvv::report {

void write_text_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (!out) throw InputError("cannot write '" + path.string() + "'");
}

}  // namespace fbvv::report
