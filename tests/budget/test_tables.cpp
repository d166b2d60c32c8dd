// The budget's tables (stages/budget/Tables.h) on hand-made stored results:
// a row carries the shift file's numbers, rounded (values 5 significant
// digits, shifts 3, errors 2), with the own reading's error and value; what
// holds of a number follows from its shifts against its own error and twice
// the shift's error, alpha's range ending at 1.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "AtomicFile.h"
#include "Errors.h"
#include "Store.h"
#include "Tables.h"

using namespace tapsim;
using namespace tapsim::budget;

namespace {

std::filesystem::path freshFolder(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("tapsim-budget-tables-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

const std::string kHeader = "quantity\tbase\tvariant\tshift\tshift_error\treplicas\tbase_error\n";

}  // namespace

TEST_CASE("a choice's label is its file's, or that of one of budget's own options") {
    const auto dir = freshFolder("labels");
    writeFileAtomically((dir / "N500.json").string(), R"j({"label": "N = 500 (1000)", "N": 500})j");
    CHECK(choiceLabel("N500", dir.string()) == "N = 500 (1000)");
    // the fit's first tap by default is fit's (kTransientFrom)
    CHECK(choiceLabel("from10", dir.string()) == "fit from tap 10 (5)");
    CHECK(choiceLabel("dc1.02", dir.string()) == "contact cut-off 1.02 d (1.04 d)");
    CHECK(choiceLabel("own", dir.string()) == "its own bootstrap error (base against itself)");
    CHECK_THROWS_WITH_AS(choiceLabel("tighter", dir.string()), doctest::Contains("choice \"tighter\": no "),
                         InputError);
    writeFileAtomically((dir / "walls1.json").string(), R"j({"analysis": {}})j");
    CHECK_THROWS_WITH_AS(choiceLabel("walls1", dir.string()), doctest::Contains("walls1.json: label: expected"),
                         InputError);
}

TEST_CASE("a row of the table: the shift rounded, the own reading's error and value, the code") {
    const auto dir = freshFolder("rows");
    writeFileAtomically((dir / "A.from10.tsv").string(),
                        "# key 0a92536fac76c1d1\n# code tapsim-fit-2/budget-1\n" + kHeader +
                            "rho_inf\t0.8726978974\t0.8729480042\t0.0002501068243\t7.625982667e-05\t50\t0.000348\n"
                            "tau\t21.99737418\tNaN\tNaN\tNaN\t0\t0.388961632\n");
    writeFileAtomically((dir / "A.own.tsv").string(), "# key 0\n# code x\n" + kHeader +
                                                          "rho_inf\t0.87270001\t0.87270001\t0\t0\t50\t0.0003486519917\n"
                                                          "tau\t21.997\t21.997\t0\t0\t50\t0.388961632\n");
    const std::string shift = (dir / "A.from10.tsv").string(), own = (dir / "A.own.tsv").string();
    const auto table = shiftTable({parseTableRow("rho_inf (A 3 %)|from10|fit|rho_inf|" + shift + "|" + own, "row"),
                                   parseTableRow("tau (A 3 %)|from10|fit|tau|" + shift + "|" + own, "row")},
                                  dir.string());
    CHECK(table ==
          "number\tchoice (default)\tkind\tbase\tvariant\tshift\tshift_error\treplicas\town_error\tvalue\tcode\n"
          "rho_inf (A 3 %)\tfit from tap 10 (5)\tfit\t0.8727\t0.87295\t0.00025\t7.6e-05\t50\t0.00035\t0.8727\t"
          "tapsim-fit-2/budget-1\n"
          "tau (A 3 %)\tfit from tap 10 (5)\tfit\t21.997\tNaN\tNaN\tNaN\t0\t0.39\t21.997\ttapsim-fit-2/budget-1\n");
    CHECK_THROWS_WITH_AS(shiftTable({parseTableRow("k|from10|fit|k|" + shift + "|" + own, "row")}, dir.string()),
                         doctest::Contains("A.own.tsv: expected a row of k"), InputError);
    CHECK_THROWS_WITH_AS(parseTableRow("k|from10|fit|k|" + shift, "option --row"),
                         doctest::Contains("option --row: expected NUMBER|CHOICE|KIND|QUANTITY|SHIFT.tsv|OWN.tsv"),
                         InputError);
}

TEST_CASE("what holds: moved beyond its own error and twice the shift's, not resolved, no fit, alpha at most 1") {
    const std::string fits = codeOf(MadeBy::fits), older = "abf00ea654e2f896";
    const auto row = [&](const std::string& number, const std::string& choice, const std::string& shift,
                         const std::string& error, const std::string& own, const std::string& value,
                         const std::string& code) {
        return number + "\t" + choice + "\tfit\t1\t1\t" + shift + "\t" + error + "\t50\t" + own + "\t" + value + "\t" +
               code + "\n";
    };
    const std::string table = "header\n" + row("alpha (A 3 %)", "big", "0.2", "0.01", "0.013", "0.9", fits) +
                              row("alpha (A 3 %)", "small", "-0.005", "0.01", "0.013", "0.9", fits) +
                              row("alpha (A 3 %)", "unclear", "0.05", "0.03", "0.013", "0.9", older) +
                              row("alpha (A 3 %)", "failed", "NaN", "NaN", "0.013", "0.9", fits) +
                              row("K (grains A)", "small", "0.1", "0.2", "0.5", "36", fits);
    const std::string holds = holdsTable(table, "budget.tsv");
    const std::string header = holds.substr(0, holds.find('\n') + 1);
    CHECK(holds.substr(header.size()) ==
          // alpha: 0.9 - 0.005 .. 0.9 + 0.2, the upper end held at 1
          "alpha (A 3 %)\t0.9\t0.013\t0.895 .. 1\tbig: 0.2\tunclear [older code]: 0.05 +- 0.03; failed (no fit)\tno\n"
          "K (grains A)\t36\t0.5\t36 .. 36.1\t-\t-\tyes\n");
    CHECK_THROWS_WITH_AS(holdsTable("header\nrho\t1\n", "budget.tsv"),
                         doctest::Contains("budget.tsv: line 2: expected the 11 columns"), InputError);
}
