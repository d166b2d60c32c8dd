#include "Sha256.h"

#include <cstdint>

#include <nettle/sha2.h>

namespace tapsim {

Sha256::Sha256() : ctx_(std::make_unique<sha256_ctx>()) { sha256_init(ctx_.get()); }

Sha256::~Sha256() = default;

void Sha256::update(const void* data, std::size_t size) {
    sha256_update(ctx_.get(), size, static_cast<const std::uint8_t*>(data));
}

std::string Sha256::hexDigest() {
    std::uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(ctx_.get(), sizeof digest, digest);
    static const char* hex = "0123456789abcdef";
    std::string s;
    s.reserve(2 * sizeof digest);
    for (const std::uint8_t byte : digest) {
        s += hex[byte >> 4];
        s += hex[byte & 0xf];
    }
    return s;
}

std::string sha256Hex(const std::string& bytes) {
    Sha256 h;
    h.update(bytes);
    return h.hexDigest();
}

}  // namespace tapsim
