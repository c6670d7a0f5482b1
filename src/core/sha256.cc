#include "core/sha256.h"

#include <openssl/evp.h>

#include "core/check.h"

namespace ifl {

std::string Sha256Hex(std::string_view data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  // One-shot EVP digest; it fails only when libcrypto itself is broken (e.g. out of memory).
  IFL_CHECK(EVP_Digest(data.data(), data.size(), digest, &size, EVP_sha256(), nullptr) == 1,
            "OpenSSL EVP_Digest(SHA-256) failed");
  IFL_CHECK(size == 32, "SHA-256 digest of {} bytes", size);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * size);
  for (unsigned int i = 0; i < size; ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 0xf];
  }
  return out;
}

}  // namespace ifl
