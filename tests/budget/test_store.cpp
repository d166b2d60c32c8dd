// The budget's store (stages/budget/Store.h) on hand-made plans and files: a
// key is the SHA-256 of the identity as Make spells it (every space counts)
// without the build's folders; a result stored under its key is current, or
// older when another code made it, and to compute under any other key.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "AtomicFile.h"
#include "Errors.h"
#include "Store.h"

using namespace tapsim;
using namespace tapsim::budget;

namespace {

// A fresh folder of its own under the system's temporary folder.
std::filesystem::path freshFolder(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("tapsim-budget-store-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace

TEST_CASE("a key is the first 16 hex digits of the identity's SHA-256") {
    // printf '%s' abc | sha256sum (FIPS 180-4's first example)
    CHECK(storeKey("abc") == "ba7816bf8f01cfea");
    // the spaces Make leaves in a command are part of it
    CHECK(storeKey("budget shift  --x tap") != storeKey("budget shift --x tap"));
}

TEST_CASE("the build's folders are left out of an identity, each everywhere, in turn") {
    const std::vector<std::string> folders = {"build/archive/paper/", "build/bin/", "work/budget/"};
    CHECK(withoutFolders("build/bin/budget shift --base work/budget/A.rho.tsv --variant work/budget/B.rho.tsv "
                         "--table x build/archive/paper/e1.db",
                         folders) == "budget shift --base A.rho.tsv --variant B.rho.tsv --table x e1.db");
    // another build folder gives the same key
    CHECK(storeKey(withoutFolders("b2/bin/budget mean", {"b2/bin/"})) ==
          storeKey(withoutFolders("build/bin/budget mean", folders)));
}

TEST_CASE("a plan's identities are kept verbatim, and a bad line is named") {
    const auto dir = freshFolder("plan");
    const auto plan = (dir / "plan.txt").string();
    writeFileAtomically(plan, "folder build/bin/\nresult s/A.tsv fits build/bin/budget shift  --x tap \n"
                              "result s/B.mean.tsv budget build/bin/budget mean\n");
    const StorePlan p = readStorePlan(plan);
    REQUIRE(p.results.size() == 2);
    CHECK(p.folders == std::vector<std::string>{"build/bin/"});
    CHECK(p.results[0].identity == "build/bin/budget shift  --x tap ");  // two spaces inside, one at the end
    CHECK(p.results[0].madeBy == MadeBy::fits);
    CHECK(p.results[1].madeBy == MadeBy::budget);
    const auto refused = [&](const std::string& text, const std::string& message) {
        writeFileAtomically(plan, text);
        CHECK_THROWS_WITH_AS(readStorePlan(plan), doctest::Contains(message.c_str()), InputError);
    };
    refused("folder b/\nresult s/A.tsv fitted cmd\n", "plan.txt: line 2: s/A.tsv: expected fits or budget");
    refused("result s/A.tsv fits\n", "line 1: expected \"result FILE fits|budget IDENTITY\"");
    refused("results s/A.tsv fits cmd\n", "line 1: expected \"folder DIR/\" or");
    refused("result s/A.tsv fits a\nresult s/A.tsv budget b\n", "line 2: s/A.tsv is planned twice");
}

TEST_CASE("a stored result is current under its key and code, older under another code, else to compute") {
    const auto dir = freshFolder("state");
    const std::vector<std::string> folders = {(dir / "work/").string()};
    const auto work = dir / "work";
    std::filesystem::create_directories(work);
    writeFileAtomically((work / "shift.tsv").string(), "quantity\tshift\nrho_inf\t0.001\n");
    const PlannedResult r{(dir / "A.tsv").string(), MadeBy::fits,
                          "budget shift --out " + (work / "shift.tsv").string()};
    CHECK(stateOf(r, folders) == StoredState::toCompute);  // not stored
    storeResult(r, folders, (work / "shift.tsv").string());
    CHECK(stateOf(r, folders) == StoredState::current);
    const auto header = readStoredHeader(r.file);
    REQUIRE(header);
    CHECK(header->key == storeKey("budget shift --out shift.tsv"));
    CHECK(header->code == codeOf(MadeBy::fits));
    CHECK(readWholeFile(r.file) ==
          "# key " + header->key + "\n# code " + codeOf(MadeBy::fits) + "\nquantity\tshift\nrho_inf\t0.001\n");
    // a mean is the budget's alone: the fits' code is not its own
    CHECK(stateOf({r.file, MadeBy::budget, r.identity}, folders) == StoredState::older);
    // another command (here: another bootstrap count) is another key
    CHECK(stateOf({r.file, MadeBy::fits, r.identity + " --bootstrap 7"}, folders) == StoredState::toCompute);

    const StorePlan plan{folders, {r, {(dir / "B.tsv").string(), MadeBy::fits, "budget power"}}};
    CHECK(resultsIn(plan, StoredState::current, false) == r.file + "\n");
    CHECK(resultsIn(plan, StoredState::toCompute, false) == (dir / "B.tsv").string() + "\n");
    writeFileAtomically((dir / "gone.tsv").string(), "# key 0\n# code 0\n");
    const std::string status = storeStatus(plan, dir.string(), false);
    CHECK(status.find("stored     " + r.file + "\n") != std::string::npos);
    CHECK(status.find("to compute " + (dir / "B.tsv").string() + "\n") != std::string::npos);
    CHECK(status.find("no rule    " + (dir / "gone.tsv").string() + " (a choice no longer measured") !=
          std::string::npos);
    CHECK(status.find("budget-status: 1 of 2 results stored") != std::string::npos);
}

TEST_CASE("an older result is to compute when code is to be recomputed") {
    const auto dir = freshFolder("older");
    writeFileAtomically((dir / "w.tsv").string(), "x\n");
    const PlannedResult r{(dir / "A.mean.tsv").string(), MadeBy::budget, "budget mean"};
    storeResult(r, {}, (dir / "w.tsv").string());
    writeFileAtomically(r.file, "# key " + storeKey("budget mean") + "\n# code budget-0\nx\n");
    const StorePlan plan{{}, {r}};
    CHECK(resultsIn(plan, StoredState::older, false) == r.file + "\n");
    CHECK(resultsIn(plan, StoredState::toCompute, true) == r.file + "\n");
    CHECK(storeStatus(plan, dir.string(), true).find("to compute " + r.file) != std::string::npos);
    CHECK(storeStatus(plan, dir.string(), false).find("older code " + r.file) != std::string::npos);
}
