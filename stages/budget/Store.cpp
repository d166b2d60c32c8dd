#include "Store.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "AtomicFile.h"
#include "Errors.h"
#include "Sha256.h"

namespace tapsim::budget {

std::string codeOf(MadeBy madeBy) {
    const std::string budget = TAPSIM_BUDGET_VERSION;
    return madeBy == MadeBy::fits ? std::string(TAPSIM_FIT_VERSION) + "/" + budget : budget;
}

StorePlan readStorePlan(const std::string& file) {
    std::istringstream in(readWholeFile(file));
    StorePlan plan;
    std::set<std::string> planned;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        const auto where = [&] { return file + ": line " + std::to_string(n) + ": "; };
        ++n;
        const auto word = line.find(' ');
        const std::string item = line.substr(0, word), rest = word == std::string::npos ? "" : line.substr(word + 1);
        if (item == "folder" && !rest.empty()) {
            plan.folders.push_back(rest);
            continue;
        }
        if (item != "result") throw InputError(where() + "expected \"folder DIR/\" or \"result FILE fits|budget IDENTITY\"");
        // (the identity is the rest of the line as it is: its spaces are part of it)
        const auto second = rest.find(' '), third = second == std::string::npos ? second : rest.find(' ', second + 1);
        if (third == std::string::npos || third + 1 >= rest.size())
            throw InputError(where() + "expected \"result FILE fits|budget IDENTITY\", got \"" + line + "\"");
        PlannedResult r{rest.substr(0, second), MadeBy::fits, rest.substr(third + 1)};
        const std::string madeBy = rest.substr(second + 1, third - second - 1);
        if (madeBy != "fits" && madeBy != "budget")
            throw InputError(where() + r.file + ": expected fits or budget (what computes it), got \"" + madeBy + "\"");
        r.madeBy = madeBy == "fits" ? MadeBy::fits : MadeBy::budget;
        if (!planned.insert(r.file).second) throw InputError(where() + r.file + " is planned twice");
        plan.results.push_back(std::move(r));
    }
    return plan;
}

std::string withoutFolders(std::string identity, const std::vector<std::string>& folders) {
    for (const auto& folder : folders)
        for (auto at = identity.find(folder); at != std::string::npos; at = identity.find(folder, at))
            identity.erase(at, folder.size());
    return identity;
}

std::string storeKey(const std::string& identity) { return sha256Hex(identity).substr(0, 16); }

std::optional<StoredHeader> readStoredHeader(const std::string& file) {
    std::ifstream in(file);
    std::string key, code;
    if (!in || !std::getline(in, key) || !std::getline(in, code)) return std::nullopt;
    const std::string keyLine = "# key ", codeLine = "# code ";
    if (key.rfind(keyLine, 0) != 0 || code.rfind(codeLine, 0) != 0) return std::nullopt;
    return StoredHeader{key.substr(keyLine.size()), code.substr(codeLine.size())};
}

StoredState stateOf(const PlannedResult& result, const std::vector<std::string>& folders) {
    const auto stored = readStoredHeader(result.file);
    if (!stored || stored->key != storeKey(withoutFolders(result.identity, folders))) return StoredState::toCompute;
    return stored->code == codeOf(result.madeBy) ? StoredState::current : StoredState::older;
}

const PlannedResult& plannedResult(const StorePlan& plan, const std::string& result, const std::string& planFile) {
    for (const auto& r : plan.results)
        if (r.file == result) return r;
    throw InputError(planFile + ": plans no result " + result + " (figures/budget.mk writes the plan)");
}

void storeResult(const PlannedResult& result, const std::vector<std::string>& folders, const std::string& work) {
    writeFileAtomically(result.file, "# key " + storeKey(withoutFolders(result.identity, folders)) + "\n# code " +
                                         codeOf(result.madeBy) + "\n" + readWholeFile(work));
}

namespace {
// The state Make acts on: an older result is to compute when recomputeCode.
StoredState actedOn(StoredState s, bool recomputeCode) {
    return s == StoredState::older && recomputeCode ? StoredState::toCompute : s;
}
}  // namespace

std::string resultsIn(const StorePlan& plan, StoredState state, bool recomputeCode) {
    std::string out;
    for (const auto& r : plan.results)
        if (actedOn(stateOf(r, plan.folders), recomputeCode) == state) out += r.file + "\n";
    return out;
}

std::string storeStatus(const StorePlan& plan, const std::string& storeDir, bool recomputeCode) {
    std::ostringstream out;
    std::set<std::string> planned;
    int stored = 0, older = 0;
    for (const auto& r : plan.results) {
        planned.insert(std::filesystem::path(r.file).lexically_normal().string());
        const StoredState s = stateOf(r, plan.folders);
        stored += s != StoredState::toCompute;
        older += s == StoredState::older;
        const StoredState acted = actedOn(s, recomputeCode);
        out << (acted == StoredState::current ? "stored     " : acted == StoredState::older ? "older code " : "to compute ")
            << r.file << "\n";
    }
    std::set<std::string> unplanned;  // sorted, as the shell lists them
    if (std::error_code ec; std::filesystem::is_directory(storeDir, ec))
        for (const auto& e : std::filesystem::directory_iterator(storeDir)) {
            const auto f = (std::filesystem::path(storeDir) / e.path().filename()).string();
            if (e.path().extension() == ".tsv" && !planned.count(std::filesystem::path(f).lexically_normal().string()))
                unplanned.insert(f);
        }
    for (const auto& f : unplanned) out << "no rule    " << f << " (a choice no longer measured: git rm it)\n";
    out << "budget-status: " << stored << " of " << plan.results.size()
        << " results stored (under the key this plan gives), " << older
        << " of them made by older versions of the fits or of budget (make budget BUDGET_RECOMPUTE=code makes them "
           "again); make budget computes the others\n";
    return out.str();
}

}  // namespace tapsim::budget
