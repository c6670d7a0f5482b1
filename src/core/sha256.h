// SHA-256 (FIPS 180-4) of a byte string as 64 lowercase hex digits: the cache key hash.
// Computed by OpenSSL libcrypto (EVP_Digest with EVP_sha256).
#pragma once

#include <string>
#include <string_view>

namespace ifl {

std::string Sha256Hex(std::string_view data);

}  // namespace ifl
