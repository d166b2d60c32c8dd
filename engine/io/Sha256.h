// SHA-256 (FIPS 180-4), for the results digest of a run file, the names of
// run files and fit results, and the archive's checksums. The hashing is
// nettle's (Debian's nettle-dev); this class only gives it the interface the
// callers use and keeps nettle out of their headers.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

struct sha256_ctx;

namespace tapsim {

class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;
    void update(const void* data, std::size_t size);
    void update(const std::string& s) { update(s.data(), s.size()); }
    // Lower-case hex of the digest of everything updated since construction;
    // the object is finished afterwards (call it once).
    std::string hexDigest();

private:
    std::unique_ptr<sha256_ctx> ctx_;
};

// Lower-case hex of the SHA-256 of `bytes`.
std::string sha256Hex(const std::string& bytes);

}  // namespace tapsim
