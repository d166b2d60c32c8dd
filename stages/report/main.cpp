// report: the Markdown page of one scale's reproduction, generated from the
// fit results and the run files, never typed (the page: Report.h).
#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "AtomicFile.h"
#include "Cli.h"
#include "Errors.h"
#include "Report.h"

namespace {
const char* kAbout = R"(Writes FILE.md (whole, then renamed), headed by --title (default: the
reproduction at scale S) and the model versions of the runs: a table of
every fitted quantity: for each --scene the Mittag-Leffler fit
DIR/NAME.ml.json (rho_inf, rho_0, tau, alpha with standard errors and
bootstrap errors), the number of runs, their taps, the CPU time the runs
cost (sum of the run files' timings) and the drift of rho over the last
fifth of taps (fit/Drift.h), noted where it is not consistent with zero;
then each --extra fit (power laws, the mobility fits: every parameter with
its error, and a note naming the scenes it is fitted from that are still
compacting); then each --tsv as a Markdown table (its # lines as text) and
each --image embedded, under its title; a list of the --provenance items
(the archive's checksum, ...); each --include file verbatim (hand-written
sections, such as where our choices differ from the study's); with
--figures, the figures DIR/figN.png embedded (all eleven must be there).
Every fit file must be a result of `fit` (NAME.ml.json one of the
mittag-leffler law); any other JSON is refused. The run files of a --scene
must be complete runs of one scene and model version, each run index once,
as many as its fit has runs; the scenes an --extra names must be --scenes of
the page; a file is given to --tsv, --image and --include once.
)";

const char* kExit = "Exit status: 0 done; 2 bad input (the message names the file and what is wrong).\n";

// The pairs of options TITLE=FILE or WHAT=VALUE (option `option`, written
// `form`), neither part empty.
tapsim::TitledItems titled(const std::vector<std::string>& args, const char* option, const char* form) {
    tapsim::TitledItems pairs;
    for (const auto& arg : args) {
        const auto eq = arg.rfind('=');  // the title may hold '=', the file name does not
        if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
            throw tapsim::InputError(std::string("option ") + option + ": expected '" + form +
                                     "' (neither part empty), got \"" + arg + "\"");
        pairs.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
    }
    return pairs;
}

// The --scene groups NAME RUN.db...: each with run files, given once, each
// run file once.
std::vector<tapsim::SceneRuns> scenesOf(const std::vector<std::vector<std::string>>& groups) {
    std::vector<tapsim::SceneRuns> scenes;
    for (const auto& group : groups) {
        if (group.size() < 2)
            throw tapsim::InputError("option --scene " + group.front() + ": no run files (NAME RUN.db...)");
        for (const auto& s : scenes)
            if (s.name == group.front()) throw tapsim::InputError("option --scene " + s.name + ": given twice");
        scenes.push_back({group.front(), {group.begin() + 1, group.end()}});
        tapsim::checkDistinctFiles(scenes.back().runs, "option --scene " + group.front());
    }
    return scenes;
}

// DIR/figN.png of the eleven figures, which the page links: none may be missing.
std::vector<std::filesystem::path> figurePngsIn(const std::string& dir) {
    std::vector<std::filesystem::path> pngs;
    for (int n = 1; n <= 11; ++n) {
        pngs.push_back(std::filesystem::path(dir) / ("fig" + std::to_string(n) + ".png"));
        if (!std::filesystem::is_regular_file(pngs.back()))
            throw tapsim::InputError("option --figures " + dir + ": " + pngs.back().string() +
                                     " is missing; draw the figures first (make figures)");
    }
    return pngs;
}

// Every file the page reads: the page must be none of them.
std::vector<std::string> inputsOf(const tapsim::ReportContent& c) {
    std::vector<std::string> inputs = c.includes;
    for (const auto& s : c.scenes) {
        inputs.insert(inputs.end(), s.runs.begin(), s.runs.end());
        inputs.push_back((c.fits / (s.name + ".ml.json")).string());
    }
    for (const auto& pairs : {c.tables, c.images})
        for (const auto& [title, file] : pairs) inputs.push_back(file);
    for (const auto& arg : c.extras) inputs.push_back(arg.substr(0, arg.find('=')));
    return inputs;
}

// The options as given.
struct ReportOptions {
    std::string scale, out, figureDir, fitDir, title;
    std::optional<std::string> figures, givenTitle;
    std::vector<std::string> extras, includes, tables, images, provenance;
    std::vector<std::vector<std::string>> scenes;  // NAME RUN.db... per --scene
};

// The content of the page the options ask for, checked.
tapsim::ReportContent contentOf(const ReportOptions& o) {
    if (std::find(tapsim::kScales.begin(), tapsim::kScales.end(), o.scale) == tapsim::kScales.end())
        throw tapsim::InputError("option --scale: expected smoke, quick or paper, got \"" + o.scale + "\"");
    tapsim::ReportContent c;
    c.scale = o.scale;
    c.tables = titled(o.tables, "--tsv", "TITLE=FILE.tsv");
    c.images = titled(o.images, "--image", "TITLE=FILE.png");
    c.provenance = titled(o.provenance, "--provenance", "WHAT=VALUE");
    for (const auto& [title, file] : c.images)
        if (!std::filesystem::is_regular_file(file))
            throw tapsim::InputError("option --image " + title + "=" + file + ": no such image file");
    // (a file given twice would show twice on the page)
    for (const auto& [option, pairs] : {std::pair{"--tsv", &c.tables}, std::pair{"--image", &c.images}}) {
        std::vector<std::string> files;
        for (const auto& [title, file] : *pairs) files.push_back(file);
        tapsim::checkDistinctFiles(files, std::string("option ") + option);
    }
    tapsim::checkDistinctFiles(o.includes, "option --include");
    c.includes = o.includes;
    c.scenes = scenesOf(o.scenes);
    c.figures = o.figures.has_value();
    if (o.figures) c.figurePngs = figurePngsIn(*o.figures);
    c.fits = o.fitDir;
    c.extras = o.extras;
    c.out = o.out;
    tapsim::checkOutput("--out", o.out, inputsOf(c));
    tapsim::checkGiven("--fits", o.fitDir, "the folder of the fits");
    if (o.givenTitle && o.givenTitle->empty())
        throw tapsim::InputError("option --title: expected the page's title, got \"\"");
    c.title = o.givenTitle ? *o.givenTitle : "Reproduction at scale `" + o.scale + "`";
    return c;
}
}  // namespace

int main(int argc, char** argv) {
    return tapsim::runMain("report", [&] {
        CLI::App app{kAbout, "report"};
        app.footer(kExit);
        ReportOptions o;
        app.add_option("--scale", o.scale, "the scale the page reports")->type_name("S")->required();
        app.add_option("--out", o.out, "the Markdown page to write")->type_name("FILE.md")->required();
        const auto* figuresOption =
            app.add_option("--figures", o.figureDir, "embed the figures DIR/figN.png")->type_name("DIR");
        app.add_option("--fits", o.fitDir, "the folder of the NAME.ml.json fits")->type_name("DIR")->required();
        const auto* titleOption =
            app.add_option("--title", o.title, "the page title (default: the reproduction at scale S)")->type_name("TEXT");
        app.add_option("--extra", o.extras,
                       "a fit result to tabulate with every parameter, and the scenes it is fitted from (their drift "
                       "is noted)")
            ->type_name("'FIT.json[=SCENE,...]'");
        app.add_option("--tsv", o.tables, "a TSV file as a Markdown table, under TITLE")->type_name("'TITLE=FILE.tsv'");
        app.add_option("--image", o.images, "an image embedded under TITLE")->type_name("'TITLE=FILE.png'");
        app.add_option("--provenance", o.provenance, "an item of the provenance list")->type_name("'WHAT=VALUE'");
        app.add_option("--include", o.includes, "a Markdown file included verbatim")->type_name("FILE.md");
        app.add_option("--scene", o.scenes, "a scene's name (its fit: DIR/NAME.ml.json) and its run files")
            ->type_name("NAME RUN.db...")
            ->expected(1, CLI::detail::expected_max_vector_size);
        tapsim::parseOptions(app, argc, argv);
        if (figuresOption->count() > 0) o.figures = o.figureDir;
        if (titleOption->count() > 0) o.givenTitle = o.title;
        const auto content = contentOf(o);
        tapsim::writeFileAtomically(o.out, tapsim::reportPage(content));
        return 0;
    });
}
