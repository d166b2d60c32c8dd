// claims: the study's claims C1-C18 judged on our results (Claims.h), and the
// steady state of each scene read both ways, as two tables of the report.
#include <sstream>
#include <string>
#include <vector>

#include "AtomicFile.h"
#include "Cli.h"
#include "ClaimFiles.h"
#include "Errors.h"

namespace {
const char* kAbout = R"(Writes two TSV tables (each whole, then renamed), which the report shows:

  --out FILE.tsv     one row per claim of the study (C1-C18, paper/claims.md):
                     the claim, what tests it and by which rule, our numbers
                     with their errors, the verdict (holds, holds in part,
                     does not hold, not tested and why; the budget's choices
                     that turn a part), the range of the budget's numbers the
                     claim reads under every choice
  --steady FILE.tsv  per scene the steady state read both ways: the plateau
                     that ends the fast rise (tap, level; fit/Drift.h), the mean
                     over the last fifth of the taps, the fitted rho_inf, and
                     the creep's slope per 100 taps

Inputs: the series folder of the figures (--fits: NAME.ml.json, NAME.se.json
and NAME.runs.tsv of each --scene; NAME.mu.json, NAME.mean.tsv and
NAME.mu.mean.tsv of each --mobility scene), the power laws (--power:
A.power.json, B.power.json), the figures' data (--figures: fig4.tsv, fig5.tsv,
fig7.tsv to fig11.tsv, stopping.tsv), the connectivity at d_c = 1.02 d of the
constant runs of Fig. 9(b) (--a2) and, if given, the budget's table (--budget).
)";
const char* kExit = "Exit status: 0 done; 2 bad input (the message names the file and what is wrong).\n";

std::string tsv(const std::vector<std::vector<std::string>>& rows) {
    std::ostringstream s;
    for (const auto& row : rows) {
        for (std::size_t k = 0; k < row.size(); ++k) {
            if (row[k].find_first_of("\t\n") != std::string::npos)
                throw std::logic_error("claims: a cell holds a tab or a newline: " + row[k]);
            s << (k ? "\t" : "") << row[k];
        }
        s << "\n";
    }
    return s.str();
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("claims", [&] {
        CLI::App app{kAbout, "claims"};
        app.footer(kExit);
        tapsim::ClaimFiles files;
        std::string out, steady;
        std::vector<std::string> sceneArgs;
        app.add_option("--out", out, "the claims table")->type_name("FILE.tsv")->required();
        app.add_option("--steady", steady, "the steady-state table")->type_name("FILE.tsv")->required();
        app.add_option("--fits", files.fits, "the figures' series folder")->type_name("DIR")->required();
        app.add_option("--power", files.power, "the folder of the power laws")->type_name("DIR")->required();
        app.add_option("--figures", files.figures, "the figures' data folder")->type_name("DIR")->required();
        app.add_option("--a2", files.a2, "the connectivity at A2")->type_name("FILE.tsv")->required();
        app.add_option("--budget", files.budget, "the budget's table")->type_name("FILE.tsv");
        app.add_option("--scene", sceneArgs, "a scene, its intensity in percent and its number of disks")
            ->type_name("NAME:XI:N")
            ->required();
        app.add_option("--mobility", files.mobility, "a scene with an Eq. 13 fit")->type_name("NAME");
        app.add_option("--arches", files.arches, "the arches' persistence at one intensity\n"
                                                 "(archtrack --persistence; C10: without two, not tested)")
            ->type_name("FILE.tsv");
        tapsim::parseOptions(app, argc, argv);
        for (const auto& a : sceneArgs) {
            const auto c1 = a.find(':'), c2 = a.rfind(':');
            if (c1 == std::string::npos || c1 == c2 || c1 == 0)
                throw tapsim::InputError("option --scene: expected NAME:XI:N, got \"" + a + "\"");
            files.scenes.push_back({a.substr(0, c1),
                                    tapsim::parseNumber(a.substr(c1 + 1, c2 - c1 - 1), "option --scene " + a + ": XI", 1e-12, 100),
                                    static_cast<int>(tapsim::parseNumber(a.substr(c2 + 1), "option --scene " + a + ": N", 1, 1e9))});
        }
        tapsim::checkOutput("--out", out, {});
        tapsim::checkOutput("--steady", steady, {});
        const auto in = tapsim::readClaimInputs(files);
        std::vector<std::vector<std::string>> claims = {
            {"claim", "the study says", "tested by (the rule)", "our numbers", "verdict", "the budget's numbers under every choice"}};
        for (const auto& r : tapsim::evaluateClaims(in)) claims.push_back({r.id, r.claim, r.tested, r.numbers, r.verdict, r.choices});
        std::vector<std::vector<std::string>> steadyRows = {
            {"scene", "plateau tap", "plateau rho", "last-fifth rho", "fitted rho_inf (Eq. 6)", "creep per 100 taps"}};
        for (const auto& r : tapsim::steadyTable(in))
            steadyRows.push_back({r.scene, r.plateauTap, r.plateau, r.lastFifth, r.rhoInf, r.creep});
        tapsim::writeFilesAtomically({{out, tsv(claims)}, {steady, tsv(steadyRows)}});
        return 0;
    });
}
