// Known-answer tests of Sha256 (nettle behind the project's interface): the
// SHA-256 examples of FIPS 180-2 (Appendix B) and NIST's test vectors.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "Sha256.h"

namespace {
std::string sha256(const std::string& message) {
    tapsim::Sha256 h;
    h.update(message);
    return h.hexDigest();
}

const std::string kMillionA(1'000'000, 'a');
constexpr const char* kMillionADigest = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
}  // namespace

TEST_CASE("SHA-256 of the FIPS 180-2 and NIST messages") {
    CHECK(sha256("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // the 448-bit message: its padding needs a second block
    CHECK(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256(kMillionA) == kMillionADigest);
}

TEST_CASE("SHA-256 fed in pieces equals the digest of the whole message") {
    SUBCASE("abc in two updates") {
        tapsim::Sha256 h;
        h.update("a", 1);
        h.update(std::string("bc"));
        CHECK(h.hexDigest() == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    }
    SUBCASE("one million 'a' in pieces that straddle the 64-byte blocks") {
        tapsim::Sha256 h;
        std::size_t done = 0;
        for (std::size_t piece = 0; done < kMillionA.size(); piece = (piece + 37) % 211) {
            const std::size_t n = std::min(piece, kMillionA.size() - done);
            h.update(kMillionA.data() + done, n);
            done += n;
        }
        CHECK(h.hexDigest() == kMillionADigest);
    }
    SUBCASE("empty updates change nothing") {
        tapsim::Sha256 h;
        h.update("", 0);
        h.update("abc", 3);
        h.update(std::string());
        CHECK(h.hexDigest() == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    }
}
