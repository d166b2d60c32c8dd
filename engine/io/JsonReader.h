// Validated reading of a JSON object (a scene, a fit request, ...).
//
// Every accessor names the value it reads by its full key path in the file
// ("scene.json: grains.eps0: expected a number in [0, 1], got 1.5") and
// throws InputError when the value is missing, of the wrong type or out of
// range. finish() rejects every key of the object that no accessor read, so
// an unknown (misspelt) key never goes unnoticed.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tapsim {

class JsonReader {
public:
    // `where` names the file; `path` the position of `object` inside it ("" at the top).
    JsonReader(const nlohmann::json& object, std::string where, std::string path = "");

    bool has(const std::string& key) const;
    // Numbers in the closed range [lo, hi].
    double number(const std::string& key, double lo, double hi);
    double number(const std::string& key, double lo, double hi, double fallback);
    std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi);
    std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi,
                         std::int64_t fallback);
    std::string string(const std::string& key);
    std::string string(const std::string& key, const std::string& fallback);
    // One of `allowed`.
    std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                       const std::string& fallback);
    JsonReader object(const std::string& key);
    // The array itself; the caller reads its elements with element().
    const nlohmann::json& array(const std::string& key);
    // Element i of the array under `key` read as an object.
    JsonReader element(const std::string& key, std::size_t i);

    // Rejects keys no accessor read.
    void finish() const;

    // The keys read with a fallback (the accessors above that take one)
    // whose value is that fallback: written at their default.
    const std::set<std::string>& atDefault() const { return atDefault_; }

    // "file: path.key: message" as an InputError.
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

private:
    const nlohmann::json& value(const std::string& key);
    std::string fullKey(const std::string& key) const;

    const nlohmann::json& object_;
    std::string where_;
    std::string path_;
    std::set<std::string> read_;
    std::set<std::string> atDefault_;
};

// Parses JSON text; InputError naming `where` and the position on a syntax error
// or a NUL byte (anywhere in the text).
nlohmann::json parseJson(const std::string& text, const std::string& where);

// The text of a JSON input file, read no further than the limit of a JSON
// input (InputError beyond it: a huge file, /dev/zero or a FIFO never fills
// the memory).
std::string readJsonText(const std::string& path);

// A JSON input file, parsed: parseJson(readJsonText(path), path).
nlohmann::json readJsonFile(const std::string& path);

// A number for a message: up to 10 significant digits, an exponent beyond
// them ("0.03", "20000000", "1e+24").
std::string formatNumber(double x);

// JSON as canonical text: keys sorted, no spaces, numbers in shortest
// round-trip form. Equal values give equal bytes.
std::string canonicalJson(const nlohmann::json& j);

}  // namespace tapsim
