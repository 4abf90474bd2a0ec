// SHA-256 (FIPS 180-4) of a byte string, lower-case hex: the hash of case files and
// result files (OpenSSL libcrypto).
#pragma once
#include <string>

namespace fbvv {

std::string sha256_hex(const std::string& bytes);

}  // namespace fbvv
