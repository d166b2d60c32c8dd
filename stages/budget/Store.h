// The budget's store (figures/budget.mk): every result of the budget (a
// shift, a mean, the creep's series) is a committed file whose first two
// lines are "# key K" and "# code C", then the result as the command made it.
//
// K, the result's key, is the first 16 hex digits of the SHA-256 of its
// identity: the command that made it and what each of its readings was
// collected from (collect's options and the entries' names), as Make spells
// them, byte for byte (spaces included), with the build's folders left out
// (so that another BUILD or FIG_WORK gives the same keys). C names the
// versions of the code that computed the numbers: the fit version and the
// budget's own for a result made of fits, the budget's alone for a mean or
// the creep.
//
// A stored result whose key is the one the plan gives is up to date, whether
// or not its inputs are here; one whose code is not the current one was made
// by older code (kept, unless it is asked to be made again).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tapsim::budget {

// What computes a result's numbers, which names its code.
enum class MadeBy {
    fits,    // fits of the readings (shift, mobility, power): the fit and budget versions
    budget,  // the budget alone (a mean over taps, the creep's series)
};

// The code of results made that way by this build: "tapsim-fit-2/budget-1", "budget-1".
std::string codeOf(MadeBy madeBy);

// One result the plan stores: its stored file, what computes it, its identity.
struct PlannedResult {
    std::string file;
    MadeBy madeBy = MadeBy::fits;
    std::string identity;
};

// The store's plan, as figures/budget.mk writes it, one item a line:
//   folder DIR/                      a build folder left out of every identity
//   result FILE fits|budget IDENTITY  a result (IDENTITY: the rest of the line, verbatim)
struct StorePlan {
    std::vector<std::string> folders;  // in the order they are left out
    std::vector<PlannedResult> results;
};

// The plan in `file`; InputError naming the file and line otherwise (an
// unknown item, a result without identity, a file planned twice).
StorePlan readStorePlan(const std::string& file);

// `identity` without the build's folders: every occurrence of each folder
// removed, the folders in turn.
std::string withoutFolders(std::string identity, const std::vector<std::string>& folders);

// The key of an identity (already without the build's folders).
std::string storeKey(const std::string& identity);

// The key and code a stored file carries; nullopt if it does not exist or
// does not start with the two lines.
struct StoredHeader {
    std::string key, code;
};
std::optional<StoredHeader> readStoredHeader(const std::string& file);

// Where a planned result stands.
enum class StoredState {
    current,    // stored under the plan's key, by the current code
    older,      // stored under the plan's key, by other code
    toCompute,  // missing, or stored under another key
};
StoredState stateOf(const PlannedResult& result, const std::vector<std::string>& folders);

// The planned result `result` of `plan`, or InputError naming it and the plan.
const PlannedResult& plannedResult(const StorePlan& plan, const std::string& result, const std::string& planFile);

// Stores `work` (a result as its command wrote it) as `result`: its key and
// code lines, then `work`'s content, written whole and then renamed.
void storeResult(const PlannedResult& result, const std::vector<std::string>& folders, const std::string& work);

// The results of `plan` in `state` (of which recomputeCode makes an older
// one to compute), their files one a line: what Make reads to know which
// results are up to date.
std::string resultsIn(const StorePlan& plan, StoredState state, bool recomputeCode);

// What is stored, for a reader (make budget-status): per planned result
// "stored     FILE", "older code FILE" or "to compute FILE" (an older one, if
// recomputeCode); per file of `storeDir` (*.tsv) the plan does not hold,
// "no rule    FILE (...)"; then a line that counts them.
std::string storeStatus(const StorePlan& plan, const std::string& storeDir, bool recomputeCode);

}  // namespace tapsim::budget
