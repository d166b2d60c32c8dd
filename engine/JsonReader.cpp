#include "JsonReader.h"

#include <cmath>
#include <sstream>

#include "Errors.h"

namespace tapsim {

namespace {
std::string shortDump(const nlohmann::json& v) {
    std::string s = v.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}
std::string formatNumber(double x) {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
}
}  // namespace

JsonReader::JsonReader(const nlohmann::json& object, std::string where, std::string path)
    : object_(object), where_(std::move(where)), path_(std::move(path)) {
    if (!object_.is_object()) {
        throw InputError(where_ + ": " + (path_.empty() ? "the top level" : path_) +
                         ": expected a JSON object, got " + shortDump(object_));
    }
}

std::string JsonReader::fullKey(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& message) const {
    throw InputError(where_ + ": " + fullKey(key) + ": " + message);
}

bool JsonReader::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonReader::value(const std::string& key) {
    auto it = object_.find(key);
    if (it == object_.end()) fail(key, "missing (required key)");
    read_.insert(key);
    return *it;
}

double JsonReader::number(const std::string& key, double lo, double hi) {
    const auto& v = value(key);
    const std::string range = "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]";
    if (!v.is_number()) fail(key, "expected a number in " + range + ", got " + shortDump(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
        fail(key, "expected a number in " + range + ", got " + shortDump(v));
    return x;
}

double JsonReader::number(const std::string& key, double lo, double hi, double fallback) {
    return has(key) ? number(key, lo, hi) : fallback;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
    const auto& v = value(key);
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!v.is_number_integer())
        fail(key, "expected an integer in " + range + ", got " + shortDump(v));
    const auto x = v.get<std::int64_t>();
    if (x < lo || x > hi) fail(key, "expected an integer in " + range + ", got " + shortDump(v));
    return x;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi,
                                 std::int64_t fallback) {
    return has(key) ? integer(key, lo, hi) : fallback;
}

std::string JsonReader::string(const std::string& key) {
    const auto& v = value(key);
    if (!v.is_string()) fail(key, "expected a string, got " + shortDump(v));
    return v.get<std::string>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
    return has(key) ? string(key) : fallback;
}

std::string JsonReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
    if (!has(key)) return fallback;
    const std::string s = string(key);
    for (const auto& a : allowed)
        if (a == s) return s;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(key, "expected one of {" + list + "}, got \"" + s + "\"");
}

JsonReader JsonReader::object(const std::string& key) {
    const auto& v = value(key);
    if (!v.is_object()) fail(key, "expected a JSON object, got " + shortDump(v));
    return JsonReader(v, where_, fullKey(key));
}

const nlohmann::json& JsonReader::array(const std::string& key) {
    const auto& v = value(key);
    if (!v.is_array()) fail(key, "expected a JSON array, got " + shortDump(v));
    return v;
}

JsonReader JsonReader::element(const std::string& key, std::size_t i) {
    const auto& a = array(key);
    return JsonReader(a.at(i), where_, fullKey(key) + "[" + std::to_string(i) + "]");
}

void JsonReader::finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        if (!read_.count(it.key()))
            throw InputError(where_ + ": " + fullKey(it.key()) +
                             ": unknown key (check its spelling against data/README.md)");
    }
}

nlohmann::json parseJson(const std::string& text, const std::string& where) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(where + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

}  // namespace tapsim
