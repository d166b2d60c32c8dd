#include "Tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "AtomicFile.h"
#include "Errors.h"
#include "JsonReader.h"
#include "Laws.h"
#include "Store.h"

namespace tapsim::budget {

namespace {

// The fields of a tab-separated line.
std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> f;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, '\t');) f.push_back(field);
    if (!line.empty() && line.back() == '\t') f.emplace_back();
    return f;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) v.push_back(line);
    return v;
}

// x printed by printf's `format` (a NaN as "nan").
std::string printed(double x, const char* format) {
    if (std::isnan(x)) return "nan";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, x);
    return buffer;
}

// `text` as a number printed by printf's `format`, or NaN as it is.
std::string formatted(const std::string& text, const char* format) {
    return text == "NaN" ? text : printed(std::strtod(text.c_str(), nullptr), format);
}

// The row of `quantity` in a stored result (quantity, base, variant, shift,
// shift_error, replicas, base_error), and the code line's value.
struct StoredRow {
    std::vector<std::string> row;
    std::string code;
};
StoredRow storedRow(const std::string& file, const std::string& quantity) {
    StoredRow r;
    for (const auto& line : lines(readWholeFile(file))) {
        if (line.rfind("# code ", 0) == 0) r.code = line.substr(7);
        auto f = fields(line);
        if (!f.empty() && f[0] == quantity) r.row = std::move(f);
    }
    if (r.row.size() != 7)
        throw InputError(file + ": expected a row of " + quantity +
                         " with 7 columns (quantity, base, variant, shift, shift_error, replicas, base_error)");
    return r;
}

// The labels of the choices the budget makes by its own options (a fit or
// an analysis of the same readings), by name.
const std::map<std::string, std::string> kOptionChoices = {
    {"plateau", "fit ends at the plateau, the end of the fast rise (last tap)"},
    {"uniform", "fit weights equal (standard errors)"},
    {"rho0-free", "rho_0 fitted (the mean at t = 0)"},
    {"rhoinf-steady", "rho_inf the last-fifth mean (fitted)"},
    {"covariance", "covariance weights (bootstrap)"},
    {"own", "its own bootstrap error (base against itself)"},
};

// A number of the same text as the label's ("10", "1.02").
std::string plain(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

}  // namespace

std::string choiceLabel(const std::string& choice, const std::string& choicesDir) {
    const auto file = std::filesystem::path(choicesDir) / (choice + ".json");
    if (std::error_code ec; std::filesystem::is_regular_file(file, ec)) {
        const auto j = readJsonFile(file.string());
        if (!j.is_object() || !j.contains("label") || !j["label"].is_string() || j["label"].get<std::string>().empty())
            throw InputError(file.string() + ": label: expected what the choice is, for the budget's tables "
                             "(a non-empty string)");
        return j["label"].get<std::string>();
    }
    if (const auto it = kOptionChoices.find(choice); it != kOptionChoices.end()) return it->second;
    // from<N>: the fit's first tap; dc<X>: the contact cut-off of Figs. 4-5 and 10 (default 1.04 d)
    if (choice.rfind("from", 0) == 0 && choice.size() > 4)
        return "fit from tap " + choice.substr(4) + " (" + plain(kTransientFrom) + ")";
    if (choice.rfind("dc", 0) == 0 && choice.size() > 2) return "contact cut-off " + choice.substr(2) + " d (1.04 d)";
    throw InputError("choice \"" + choice + "\": no " + file.string() + " and no choice of budget's options (from<N>, " +
                     "plateau, uniform, rho0-free, rhoinf-steady, covariance, own, dc<cut-off>)");
}

TableRow parseTableRow(const std::string& text, const std::string& what) {
    std::vector<std::string> p;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, '|');) p.push_back(part);
    if (p.size() != 6 || std::any_of(p.begin(), p.end(), [](const std::string& s) { return s.empty(); }))
        throw InputError(what + ": expected NUMBER|CHOICE|KIND|QUANTITY|SHIFT.tsv|OWN.tsv, got \"" + text + "\"");
    return {p[0], p[1], p[2], p[3], p[4], p[5]};
}

std::string shiftTable(const std::vector<TableRow>& rows, const std::string& choicesDir) {
    std::string out = "number\tchoice (default)\tkind\tbase\tvariant\tshift\tshift_error\treplicas\town_error\tvalue\tcode\n";
    for (const auto& r : rows) {
        const auto own = storedRow(r.ownFile, r.quantity).row;
        const auto [shift, code] = storedRow(r.shiftFile, r.quantity);
        out += r.number + "\t" + choiceLabel(r.choice, choicesDir) + "\t" + r.kind + "\t" +
               formatted(shift[1], "%.5g") + "\t" + formatted(shift[2], "%.5g") + "\t" + formatted(shift[3], "%.3g") +
               "\t" + formatted(shift[4], "%.2g") + "\t" + shift[5] + "\t" + formatted(own[6], "%.2g") + "\t" +
               formatted(own[1], "%.5g") + "\t" + code + "\n";
    }
    return out;
}

std::string holdsTable(const std::string& shiftTableText, const std::string& file) {
    struct Number {
        std::string name, value, own, moved, unresolved;
        double lo = 0, hi = 0;
    };
    std::vector<Number> numbers;  // in the order of their first rows
    std::map<std::string, std::size_t> index;
    const auto add = [](std::string& list, const std::string& item) { list += (list.empty() ? "" : "; ") + item; };
    const auto all = lines(shiftTableText);
    for (std::size_t n = 1; n < all.size(); ++n) {
        const auto f = fields(all[n]);
        if (f.size() != 11)
            throw InputError(file + ": line " + std::to_string(n + 1) + ": expected the 11 columns of budget table");
        // (a number's value and own error are those of its first row)
        if (!index.count(f[0])) {
            index[f[0]] = numbers.size();
            numbers.push_back({f[0], f[9], f[8], "", ""});
        }
        Number& k = numbers[index[f[0]]];
        const bool current = f[10] == codeOf(MadeBy::fits) || f[10] == codeOf(MadeBy::budget);
        const std::string choice = f[1] + (current ? "" : " [older code]");
        if (f[5] == "NaN") {
            add(k.unresolved, choice + " (no fit)");
            continue;
        }
        const double shift = std::strtod(f[5].c_str(), nullptr), own = std::strtod(k.own.c_str(), nullptr),
                     error = std::strtod(f[6].c_str(), nullptr);
        k.lo = std::min(k.lo, shift);
        k.hi = std::max(k.hi, shift);
        // (a comparison with a NaN error is false: not moved, not unresolved)
        if (std::abs(shift) > own && std::abs(shift) > 2 * error)
            add(k.moved, choice + ": " + f[5]);
        else if (std::abs(shift) > own)
            add(k.unresolved, choice + ": " + f[5] + " +- " + f[6]);
    }
    std::string out = "number\tvalue\tits own error\tvalue under the choices (from, to)\tmoved beyond its own error "
                      "by\tnot resolved (shift above its own error, below twice the shift error)\tholds under every "
                      "choice\n";
    for (auto& k : numbers) {
        const double value = std::strtod(k.value.c_str(), nullptr);
        if (k.name.rfind("alpha", 0) == 0 && value + k.hi > 1) k.hi = 1 - value;
        const std::string range = printed(value + k.lo, "%.4g") + " .. " + printed(value + k.hi, "%.4g");
        out += k.name + "\t" + k.value + "\t" + k.own + "\t" + range + "\t" + (k.moved.empty() ? "-" : k.moved) + "\t" +
               (k.unresolved.empty() ? "-" : k.unresolved) + "\t" +
               (!k.moved.empty() ? "no" : !k.unresolved.empty() ? "not resolved" : "yes") + "\n";
    }
    return out;
}

}  // namespace tapsim::budget
