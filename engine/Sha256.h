// SHA-256 (FIPS 180-4), for the results digest of a run file.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace tapsim {

class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t size);
    void update(const std::string& s) { update(s.data(), s.size()); }
    // Lower-case hex of the digest; the object is finished afterwards.
    std::string hexDigest();

private:
    void block(const std::uint8_t* p);
    std::array<std::uint32_t, 8> h_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t used_ = 0;
    std::uint64_t bytes_ = 0;
};

}  // namespace tapsim
