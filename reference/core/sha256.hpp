#pragma once
// SHA-256 (FIPS 180-4, computed by OpenSSL's libcrypto) of a byte string, as lowercase hex: golden files record
// the digest of their input.
#include <string>

namespace gsm {
std::string sha256_hex(const std::string& bytes);
}
