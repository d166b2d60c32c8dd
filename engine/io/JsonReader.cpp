#include "JsonReader.h"

#include <cmath>
#include <sstream>

#include "AtomicFile.h"
#include "Errors.h"

namespace tapsim {

std::string formatNumber(double x) {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
}

namespace {

// Limits of every JSON input (data/README.md, "JSON inputs").
constexpr std::size_t kMaxJsonBytes = 1 << 20;
constexpr std::size_t kMaxJsonDepth = 64;

std::string shortDump(const nlohmann::json& v) {
    std::string s = v.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// nlohmann's own DOM parser, plus what it lacks: a depth limit (its documents
// are destroyed and printed recursively, so a deep one crashes the process),
// refusal of duplicate keys (it keeps the last one silently) and messages
// that name the key path where the text went wrong.
class DocumentBuilder : public nlohmann::json::json_sax_t {
public:
    explicit DocumentBuilder(std::string where) : where_(std::move(where)) {}
    nlohmann::json take() { return std::move(root_); }

    bool null() override { return scalar(nullptr); }
    bool boolean(bool v) override { return scalar(v); }
    bool number_integer(number_integer_t v) override { return scalar(v); }
    bool number_unsigned(number_unsigned_t v) override { return scalar(v); }
    bool number_float(number_float_t v, const string_t&) override { return scalar(v); }
    bool string(string_t& v) override { return scalar(std::move(v)); }
    bool binary(binary_t& v) override { return scalar(std::move(v)); }
    bool start_object(std::size_t) override { return open(nlohmann::json::object()); }
    bool start_array(std::size_t) override { return open(nlohmann::json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        Level& top = open_.back();
        if (top.node->contains(k))
            throw InputError(where_ + ": " + path(k) + ": duplicate key (each key may appear once in an object)");
        top.key = std::move(k);
        return true;
    }
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::json::exception& e) override {
        const std::string at = open_.empty() ? "" : " (near " + path() + ")";
        if (e.id == 406)  // out_of_range: a number beyond the doubles
            throw InputError(where_ + ": " + path() + ": the number " +
                             token + " is beyond the range of a double (about 1.8e308)");
        // (the library's message without its "[json.exception.parse_error.101] " tag)
        const std::string what = e.what(), tag = "] ";
        const auto end = what.rfind("[json.exception", 0) == 0 ? what.find(tag) : std::string::npos;
        throw InputError(where_ + ": not valid JSON at byte " + std::to_string(position) + at + ": " +
                         (end == std::string::npos ? what : what.substr(end + tag.size())));
    }

private:
    struct Level {
        nlohmann::json* node;  // an object or array being filled
        std::string key;       // objects: the key of the value being read
    };

    // The key path of the value being read ("grains.eps0", "intensity[1].xi").
    std::string path(const std::string& lastKey = "") const {
        std::string p;
        for (std::size_t i = 0; i < open_.size(); ++i) {
            const Level& l = open_[i];
            const bool last = i + 1 == open_.size();  // the others hold their open child last
            if (l.node->is_object()) p += (p.empty() ? "" : ".") + (last && !lastKey.empty() ? lastKey : l.key);
            else p += "[" + std::to_string(l.node->size() - (last ? 0 : 1)) + "]";
        }
        if (p.size() > 60) p = p.substr(0, 57) + "...";
        return p.empty() ? "the top level" : p;
    }

    bool scalar(nlohmann::json v) {
        put(std::move(v));
        return true;
    }
    nlohmann::json* put(nlohmann::json v) {
        if (open_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Level& top = open_.back();
        if (top.node->is_object()) return &((*top.node)[top.key] = std::move(v));
        top.node->push_back(std::move(v));
        return &top.node->back();
    }
    bool open(nlohmann::json container) {
        if (open_.size() >= kMaxJsonDepth)
            throw InputError(where_ + ": " + path() + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels of objects and arrays, the most a JSON input may have (data/README.md)");
        open_.push_back({put(std::move(container)), ""});
        return true;
    }
    bool close() {
        open_.pop_back();
        return true;
    }

    std::string where_;
    nlohmann::json root_;
    std::vector<Level> open_;
};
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
    if (!has(key)) return fallback;
    const double x = number(key, lo, hi);
    if (x == fallback) atDefault_.insert(key);
    return x;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
    const auto& v = value(key);
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!v.is_number_integer())
        fail(key, "expected an integer in " + range + ", got " + shortDump(v));
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
        fail(key, "expected an integer in " + range + ", got " + shortDump(v));
    const auto x = v.get<std::int64_t>();
    if (x < lo || x > hi) fail(key, "expected an integer in " + range + ", got " + shortDump(v));
    return x;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi,
                                 std::int64_t fallback) {
    if (!has(key)) return fallback;
    const std::int64_t x = integer(key, lo, hi);
    if (x == fallback) atDefault_.insert(key);
    return x;
}

std::string JsonReader::string(const std::string& key) {
    const auto& v = value(key);
    if (!v.is_string()) fail(key, "expected a string, got " + shortDump(v));
    return v.get<std::string>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    std::string s = string(key);
    if (s == fallback) atDefault_.insert(key);
    return s;
}

std::string JsonReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
    if (!has(key)) return fallback;
    const std::string s = string(key);
    for (const auto& a : allowed)
        if (a == s) {
            if (s == fallback) atDefault_.insert(key);
            return s;
        }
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

namespace {
// (size: the text's length, or "" where the file was read no further)
[[noreturn]] void tooLong(const std::string& where, const std::string& size) {
    throw InputError(where + ": " + (size.empty() ? "" : size + " bytes, ") + "more than the " +
                     std::to_string(kMaxJsonBytes) + " bytes (1 MiB) a JSON input may have (data/README.md); "
                     "write long tap lists as {\"from\", \"to\", \"step\"} ranges");
}
}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& where) {
    if (text.size() > kMaxJsonBytes) tooLong(where, std::to_string(text.size()));
    // (nlohmann's lexer takes a NUL byte for the end of the text: what follows would be ignored)
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw InputError(where + ": a NUL byte at byte " + std::to_string(nul) +
                         "; JSON text holds none (a binary or damaged file?)");
    DocumentBuilder builder(where);
    nlohmann::json::sax_parse(text, &builder);
    return builder.take();
}

std::string readJsonText(const std::string& path) {
    std::string text = readWholeFile(path, kMaxJsonBytes + 1);
    if (text.size() > kMaxJsonBytes) tooLong(path, "");
    return text;
}

nlohmann::json readJsonFile(const std::string& path) { return parseJson(readJsonText(path), path); }

std::string canonicalJson(const nlohmann::json& j) { return j.dump(); }

}  // namespace tapsim
