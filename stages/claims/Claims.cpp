#include "Claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include <gsl/gsl_cdf.h>

#include "Errors.h"
#include "LeastSquares.h"

namespace tapsim {

const std::vector<double>& Block::column(const std::string& column) const {
    const auto it = columns.find(column);
    if (it == columns.end()) throw InputError(name + ": has no column " + column);
    return it->second;
}

const std::vector<std::string>& Block::text(const std::string& column) const {
    const auto it = texts.find(column);
    if (it == texts.end()) throw InputError(name + ": has no column " + column);
    return it->second;
}

namespace {

// ---- numbers and their text -------------------------------------------------

bool known(const Estimate& m) { return std::isfinite(m.value); }
double errorOf(const Estimate& m) { return std::isfinite(m.error) ? m.error : 0.0; }

// a above b by more than twice their errors added in quadrature
bool above(const Estimate& a, const Estimate& b) {
    return known(a) && known(b) && a.value - b.value > 2.0 * std::hypot(errorOf(a), errorOf(b));
}
bool apart(const Estimate& a, const Estimate& b) { return above(a, b) || above(b, a); }
Estimate difference(const Estimate& a, const Estimate& b) { return {a.value - b.value, std::hypot(errorOf(a), errorOf(b))}; }

std::string text(double x, int digits = 4) {
    if (!std::isfinite(x)) return "NaN";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}
std::string text(const Estimate& m) {
    if (!known(m)) return "—";
    return std::isfinite(m.error) ? text(m.value) + " ± " + text(m.error, 2) : text(m.value);
}
std::string join(const std::vector<std::string>& parts, const std::string& by = "; ") {
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : by) + p;
    return s;
}
std::string label(const SceneResult& s) { return s.grains + " " + text(s.xi) + " %"; }

// The weighted least-squares slope of y on x (errors scaled by chi^2/dof, as every fit's).
Estimate slopeOf(const std::vector<double>& x, const std::vector<Estimate>& y) {
    std::vector<double> design, values, sigma;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (known(y[i])) {
            design.insert(design.end(), {1.0, x[i]});
            values.push_back(y[i].value);
            sigma.push_back(errorOf(y[i]) > 0 ? errorOf(y[i]) : 1.0);
        }
    if (values.size() < 3) return {};
    const LeastSquaresResult r = linearLeastSquares(design, values, sigma, 2);
    if (!r.converged) return {};
    return {r.parameters[1], r.errors[1]};
}

// ---- the inputs, by name ----------------------------------------------------

std::vector<const SceneResult*> scenesOf(const ClaimInputs& in, const std::string& grains) {
    std::vector<const SceneResult*> v;
    for (const auto& s : in.scenes)
        if (s.grains == grains) v.push_back(&s);
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->xi < b->xi; });
    return v;
}
std::vector<std::string> grainsOf(const ClaimInputs& in) {
    std::set<std::string> g;
    for (const auto& s : in.scenes) g.insert(s.grains);
    return {g.begin(), g.end()};
}
const Block* blockOf(const ClaimInputs& in, const std::string& name) {
    const auto it = in.blocks.find(name);
    return it == in.blocks.end() ? nullptr : &it->second;
}
// the row of a block whose first column equals x (-1: none)
long rowOf(const Block& b, const std::string& xColumn, double x) {
    const auto& c = b.column(xColumn);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i] == x) return static_cast<long>(i);
    return -1;
}
Estimate cell(const Block& b, const std::string& column, long row) {
    const auto& v = b.column(column);
    if (row < 0 || static_cast<std::size_t>(row) >= v.size()) return {};
    const auto it = b.columns.find(column + "_sem");
    return {v[static_cast<std::size_t>(row)], it == b.columns.end() ? NAN : it->second[static_cast<std::size_t>(row)]};
}
// the mean of a column over rows [from, to], its error the mean of the rows' errors
// (successive taps of the same runs are not independent: no 1/sqrt(n))
Estimate meanOverRows(const Block& b, const std::string& column, std::size_t from, std::size_t to) {
    const auto& v = b.column(column);
    const auto it = b.columns.find(column + "_sem");
    double sum = 0, err = 0;
    int n = 0;
    for (std::size_t i = from; i <= to && i < v.size(); ++i, ++n) {
        sum += v[i];
        if (it != b.columns.end()) err += it->second[i];
    }
    return n ? Estimate{sum / n, err / n} : Estimate{};
}

// ---- budget numbers ---------------------------------------------------------

// Our value of a number as the budget names it ("tau (A 0.5 %)", "K (grains A)").
using Values = std::map<std::string, Estimate>;
Values budgetNames(const ClaimInputs& in) {
    Values v;
    for (const auto& s : in.scenes) {
        const std::string at = " (" + label(s) + ")";
        v["tau" + at] = s.tau;
        v["alpha" + at] = s.alpha;
        v["rho_inf" + at] = s.rhoInf;
    }
    for (const auto& [g, p] : in.power) {
        v["K (grains " + g + ")"] = p.K;
        v["gamma (grains " + g + ")"] = p.gamma;
    }
    return v;
}

// A part of a claim's rule: whether it holds for given values of the budget's
// numbers (`uses`: those it reads), and what it says.
struct Part {
    std::string says;
    bool holds = false;
    std::vector<std::string> uses;                 // budget numbers (empty: no budget)
    std::function<bool(const Values&)> rule;       // set when `uses` is
};

// The choices of the budget that turn a part's verdict, and the range of each
// number it uses under every choice.
struct Robustness {
    std::vector<std::string> turning;
    std::vector<std::string> ranges;
};
Robustness robustness(const ClaimInputs& in, const Values& ours, const Part& part) {
    Robustness r;
    if (part.uses.empty() || in.budget.empty()) return r;
    std::map<std::string, Values> byChoice;
    std::map<std::string, std::pair<double, double>> range;
    for (const auto& row : in.budget) {
        if (std::find(part.uses.begin(), part.uses.end(), row.number) == part.uses.end() || !std::isfinite(row.shift))
            continue;
        auto& v = byChoice.try_emplace(row.choice, ours).first->second;
        v[row.number].value += row.shift;
        auto& [lo, hi] = range.try_emplace(row.number, 0.0, 0.0).first->second;
        lo = std::min(lo, row.shift);
        hi = std::max(hi, row.shift);
    }
    for (const auto& [choice, values] : byChoice)
        if (part.rule(values) != part.holds) r.turning.push_back(choice);
    for (const auto& name : part.uses)
        if (const auto it = range.find(name); it != range.end() && ours.count(name))
            r.ranges.push_back(name + " " + text(ours.at(name).value + it->second.first) + " .. " +
                               text(ours.at(name).value + it->second.second));
    return r;
}

// A claim: its parts make the verdict.
struct Claim {
    std::string id, claim, tested;
    std::vector<Part> parts;
    std::string whyUntested;  // not tested, and why
};

ClaimRow rowOf(const ClaimInputs& in, const Values& ours, const Claim& c) {
    ClaimRow row{c.id, c.claim, c.tested, "", "", ""};
    if (!c.whyUntested.empty()) {
        row.verdict = "not tested: " + c.whyUntested;
        row.numbers = "—";
        row.choices = "—";
        return row;
    }
    std::vector<std::string> says, failing, turning, ranges;
    int holding = 0;
    for (std::size_t k = 0; k < c.parts.size(); ++k) {
        const Part& p = c.parts[k];
        const std::string tag = "(" + std::string(1, static_cast<char>('a' + k)) + ")";
        says.push_back(tag + " " + p.says + (p.holds ? "" : " [does not hold]"));
        if (p.holds) ++holding; else failing.push_back(tag);
        const Robustness r = robustness(in, ours, p);
        if (!r.turning.empty()) turning.push_back(tag + (p.holds ? " fails under " : " holds under ") + join(r.turning, ", "));
        ranges.insert(ranges.end(), r.ranges.begin(), r.ranges.end());
    }
    row.numbers = join(says);
    const bool all = holding == static_cast<int>(c.parts.size());
    row.verdict = all ? "holds" : holding == 0 ? "does not hold" : "holds in part (not " + join(failing, ", ") + ")";
    if (!turning.empty()) row.verdict += "; under the budget's choices: " + join(turning);
    std::sort(ranges.begin(), ranges.end());
    ranges.erase(std::unique(ranges.begin(), ranges.end()), ranges.end());
    row.choices = ranges.empty() ? "—" : join(ranges);
    return row;
}

// a - b of two of our numbers by their budget names (unknown where either is missing)
Estimate differenceOf(const Values& v, const std::string& a, const std::string& b) {
    return v.count(a) && v.count(b) ? difference(v.at(a), v.at(b)) : Estimate{};
}

// A part over budget numbers: judged on ours now, kept for the choices.
Part budgetPart(const Values& ours, std::string says, std::vector<std::string> uses,
                std::function<bool(const Values&)> rule) {
    for (const auto& u : uses)
        if (!ours.count(u)) return Part{says + " [not measured]", false, {}, {}};
    Part p{std::move(says), rule(ours), std::move(uses), std::move(rule)};
    return p;
}
Part plainPart(std::string says, bool holds) { return Part{std::move(says), holds, {}, {}}; }

// ---- the claims -------------------------------------------------------------

const double kChi2Good = 2.0;  // a law fits: chi^2/dof at most this (the weights are the mean's standard errors)

Claim c1(const ClaimInputs& in) {
    Claim c{"C1", "after 5-10 taps rho(t) follows Eq. 6, rho_0 the density at t = 0",
            "Eq. 6 with rho_0 the measured mean at t = 0, fitted from tap 5, every scene of Figs. 1-2; "
            "it fits where it converges with chi^2/dof <= 2",
            {}, ""};
    std::vector<std::string> bad, all;
    for (const auto& s : in.scenes) {
        all.push_back(label(s) + " " + (s.converged ? text(s.chi2PerDof, 3) : "no fit"));
        if (!s.converged || s.chi2PerDof > kChi2Good) bad.push_back(label(s));
    }
    c.parts.push_back(plainPart("chi^2/dof: " + join(all, ", ") + (bad.empty() ? "" : "; not fitting: " + join(bad, ", ")),
                                bad.empty() && !in.scenes.empty()));
    return c;
}

Claim c2(const ClaimInputs& in) {
    Claim c{"C2", "a stretched exponential fits about as well from 5-15 taps on, with a somewhat larger tau",
            "the stretched exponential (rho_0 measured, from tap 5) beside Eq. 6: as well where its chi^2/dof is at "
            "most 1.5 times Eq. 6's; larger tau where its tau exceeds Eq. 6's",
            {}, ""};
    std::vector<std::string> worse, smaller, ratios;
    int both = 0;
    for (const auto& s : in.scenes) {
        if (!s.converged || !s.stretchedConverged) continue;
        ++both;
        ratios.push_back(label(s) + " " + text(s.stretchedTau.value / s.tau.value, 3));
        if (s.stretchedChi2PerDof > 1.5 * s.chi2PerDof) worse.push_back(label(s) + " (" + text(s.stretchedChi2PerDof, 3) +
                                                                         " against " + text(s.chi2PerDof, 3) + ")");
        if (!(s.stretchedTau.value > s.tau.value)) smaller.push_back(label(s));
    }
    c.parts.push_back(plainPart("fits as well in " + std::to_string(both - static_cast<int>(worse.size())) + " of " +
                                    std::to_string(both) + " scenes" + (worse.empty() ? "" : "; worse: " + join(worse, ", ")),
                                both > 0 && worse.empty()));
    c.parts.push_back(plainPart("tau(stretched) / tau(Eq. 6): " + join(ratios, ", "), both > 0 && smaller.empty()));
    return c;
}

// The weighted slope over intensity (xi in %, or xi^(1/2)) of a per-scene number of one grains.
Estimate slopeOver(const ClaimInputs& in, const std::string& grains, bool sqrtXi, Estimate SceneResult::*of) {
    std::vector<double> x;
    std::vector<Estimate> y;
    for (const auto* s : scenesOf(in, grains)) {
        x.push_back(sqrtXi ? std::sqrt(s->xi) : s->xi);
        y.push_back(s->*of);
    }
    return slopeOf(x, y);
}

// The slope as a part: the number falls (sign -1) or rises (+1) with the intensity beyond its error.
Part trend(const ClaimInputs& in, const std::string& grains, const std::string& what, int sign, bool sqrtXi,
           Estimate SceneResult::*of) {
    const Estimate slope = slopeOver(in, grains, sqrtXi, of);
    const bool holds = known(slope) && sign * slope.value > 2.0 * errorOf(slope);
    return plainPart(what + " of " + grains + " against " + (sqrtXi ? "xi^(1/2)" : "xi (%)") + ": slope " + text(slope),
                     holds);
}

// The scenes of grains A and B at the same intensity where `of` is known for both.
std::vector<std::pair<const SceneResult*, const SceneResult*>> sharedIntensities(const ClaimInputs& in,
                                                                                 Estimate SceneResult::*of) {
    std::vector<std::pair<const SceneResult*, const SceneResult*>> pairs;
    for (const auto* a : scenesOf(in, "A"))
        for (const auto* b : scenesOf(in, "B"))
            if (a->xi == b->xi && known(a->*of) && known(b->*of)) pairs.emplace_back(a, b);
    return pairs;
}

Claim c3(const ClaimInputs& in, const Values& ours) {
    Claim c{"C3", "compaction is slower at lower intensity and ends at a higher stationary density",
            "tau falls with xi: gamma of Eq. 9 above 0 beyond its error; the stationary density (read as the mean over "
            "the last fifth of the taps) falls with xi: its weighted slope below 0 beyond its error",
            {}, ""};
    for (const auto& g : grainsOf(in)) {
        const std::string gamma = "gamma (grains " + g + ")";
        c.parts.push_back(budgetPart(ours, gamma + " = " + text(ours.count(gamma) ? ours.at(gamma) : Estimate{}), {gamma},
                                     [gamma](const Values& v) { return v.at(gamma).value > 2.0 * errorOf(v.at(gamma)); }));
    }
    for (const auto& g : grainsOf(in))
        c.parts.push_back(trend(in, g, "last-fifth rho", -1, false, &SceneResult::lastFifth));
    return c;
}

Claim c4(const ClaimInputs& in, const Values& ours) {
    Claim c{"C4", "tau = K xi^(-gamma/2) (Eq. 9); gamma about the same for A and B, K not (A relaxes more slowly)",
            "the power law through Fig. 2's tau (xi in %, K in taps), weighted by their bootstrap errors: it fits with "
            "chi^2/dof <= 2; gamma of A and B within twice their combined error; K of A above K of B beyond it",
            {}, ""};
    std::vector<std::string> fits;
    bool fit = in.power.size() == 2;
    for (const auto& [g, p] : in.power) {
        fits.push_back(g + ": K " + text(p.K) + ", gamma " + text(p.gamma) + ", chi^2/dof " + text(p.chi2PerDof, 3));
        fit = fit && p.converged && p.chi2PerDof <= kChi2Good;
    }
    c.parts.push_back(plainPart(join(fits, "; "), fit));
    const std::string gA = "gamma (grains A)", gB = "gamma (grains B)", kA = "K (grains A)", kB = "K (grains B)";
    c.parts.push_back(budgetPart(ours, "gamma A - B = " + text(differenceOf(ours, gA, gB)),
                                 {gA, gB}, [=](const Values& v) { return !apart(v.at(gA), v.at(gB)); }));
    c.parts.push_back(budgetPart(ours, "K A - B = " + text(differenceOf(ours, kA, kB)),
                                 {kA, kB}, [=](const Values& v) { return above(v.at(kA), v.at(kB)); }));
    return c;
}

Claim c5(const ClaimInputs& in, const Values& ours) {
    Claim c{"C5", "alpha depends clearly on the intensity and the grains; at strong tapping alpha approaches 1",
            "alpha of Eq. 6 (rho_0 measured): its weighted slope against xi^(1/2) beyond its error, per grains (on the "
            "intensity), A and B apart beyond their errors at half the shared intensities or more (on the grains), "
            "and rising towards 1: the slope above 0 beyond its error, and alpha of A at 3 % above that at 0.5 %",
            {}, ""};
    for (const auto& g : grainsOf(in))
        c.parts.push_back(trend(in, g, "alpha", +1, true, &SceneResult::alpha));
    const auto shared = sharedIntensities(in, &SceneResult::alpha);
    const auto differ = std::count_if(shared.begin(), shared.end(), [](auto ab) { return apart(ab.first->alpha, ab.second->alpha); });
    c.parts.push_back(plainPart("A and B apart at " + std::to_string(differ) + " of " + std::to_string(shared.size()) +
                                    " shared intensities",
                                !shared.empty() && 2 * static_cast<std::size_t>(differ) >= shared.size()));
    const std::string lo = "alpha (A 0.5 %)", hi = "alpha (A 3 %)";
    c.parts.push_back(budgetPart(ours, "alpha A 3 % - 0.5 % = " + text(differenceOf(ours, hi, lo)),
                                 {lo, hi}, [=](const Values& v) { return above(v.at(hi), v.at(lo)); }));
    return c;
}

Claim c6(const ClaimInputs& in, const Values& ours) {
    Claim c{"C6", "rho_inf falls with the intensity, more steeply for A than B; at equal intensity B's is higher",
            "rho_inf of Eq. 6: its weighted slope against xi (%) below 0 beyond its error per grains, A's below B's "
            "beyond their errors, B's above A's beyond their errors at every shared intensity; and of A, 0.5 % above "
            "3 % above 5 %",
            {}, ""};
    std::vector<Estimate> slopes;
    for (const auto& g : grainsOf(in)) {
        slopes.push_back(slopeOver(in, g, false, &SceneResult::rhoInf));
        c.parts.push_back(plainPart("slope of " + g + " " + text(slopes.back()),
                                    known(slopes.back()) && -slopes.back().value > 2.0 * errorOf(slopes.back())));
    }
    c.parts.push_back(plainPart("A's slope below B's", slopes.size() == 2 && above(slopes[1], slopes[0])));
    const auto shared = sharedIntensities(in, &SceneResult::rhoInf);
    std::vector<std::string> notAbove;
    for (const auto& [a, b] : shared)
        if (!above(b->rhoInf, a->rhoInf)) notAbove.push_back(text(a->xi) + " %");
    c.parts.push_back(plainPart("B above A at " + std::to_string(shared.size() - notAbove.size()) + " of " +
                                    std::to_string(shared.size()) + " shared intensities" +
                                    (notAbove.empty() ? "" : " (not at " + join(notAbove, ", ") + ")"),
                                !shared.empty() && notAbove.empty()));
    const std::string r1 = "rho_inf (A 0.5 %)", r3 = "rho_inf (A 3 %)", r5 = "rho_inf (A 5 %)";
    c.parts.push_back(budgetPart(ours, "rho_inf of A at 0.5, 3, 5 %: " +
                                           (ours.count(r1) && ours.count(r3) && ours.count(r5)
                                                ? text(ours.at(r1)) + ", " + text(ours.at(r3)) + ", " + text(ours.at(r5))
                                                : std::string("—")),
                                 {r1, r3, r5},
                                 [=](const Values& v) { return above(v.at(r1), v.at(r3)) && above(v.at(r3), v.at(r5)); }));
    return c;
}

Claim c7(const ClaimInputs& in) {
    Claim c{"C7", "mu(t) follows Eq. 13 with the density fit's tau and alpha and one k; Eq. 18 at high normalised density",
            "Eq. 13 fitted to the mean mu(t) from tap 5 with Eq. 6's tau and alpha (Fig. 3): it fits with chi^2/dof <= 2; "
            "Eq. 18: mu = c (1 - rho~)^m fitted to the taps from 5 on where 0.8 <= rho~ <= 0.98 and mu > 0 (rho~ "
            "from Eq. 6's fit, rho_0 measured), m within twice its error (alpha's added) of 1 + 1/alpha",
            {}, ""};
    if (in.mobility.empty()) {
        c.whyUntested = "no mobility fits among the inputs";
        return c;
    }
    for (const auto& m : in.mobility) {
        c.parts.push_back(plainPart(m.scene + ": k " + text(m.k) + ", chi^2/dof " + text(m.chi2PerDof, 3),
                                    m.converged && m.chi2PerDof <= kChi2Good));
        const auto s = std::find_if(in.scenes.begin(), in.scenes.end(), [&](const SceneResult& r) { return r.name == m.scene; });
        if (s == in.scenes.end() || !m.eq18Converged) {
            c.parts.push_back(plainPart(m.scene + ": Eq. 18 not fitted (" + std::to_string(m.eq18Points) + " points)", false));
            continue;
        }
        const Estimate predicted{1.0 + 1.0 / s->alpha.value, errorOf(s->alpha) / (s->alpha.value * s->alpha.value)};
        c.parts.push_back(plainPart(m.scene + ": Eq. 18's m " + text(m.m) + " (" + std::to_string(m.eq18Points) +
                                        " taps) against 1 + 1/alpha = " + text(predicted),
                                    !apart(m.m, predicted)));
    }
    return c;
}

// early (tap 0) against late (the last fifth) of a per-tap column
struct Change {
    Estimate early, late;
};
Change changeOf(const Block& b, const std::string& column) {
    const auto& taps = b.column("tap");
    const auto n = taps.size();
    return {cell(b, column, 0), meanOverRows(b, column, n - (n - 1) / 5 - 1, n - 1)};
}

Claim c8(const ClaimInputs& in) {
    Claim c{"C8", "at 3 % <N_c> grows during compaction for each contact distance 1.02, 1.04, 1.06 d, and depends on it",
            "Fig. 4: <N_c> at t = 0 against its mean over the last fifth of the taps (errors: the standard errors over "
            "runs); grows where it rises beyond them; depends on d_c where the late means of neighbouring cut-offs "
            "are apart beyond them",
            {}, ""};
    std::vector<std::string> cuts = {"1.02", "1.04", "1.06"};
    std::vector<Estimate> lates;
    for (const auto& d : cuts) {
        const Block* b = blockOf(in, "fig4/" + d + ".tsv");
        if (!b) {
            c.whyUntested = "Fig. 4's data has no block fig4/" + d + ".tsv";
            return c;
        }
        const Change ch = changeOf(*b, "mean_coordination");
        lates.push_back(ch.late);
        c.parts.push_back(plainPart(d + " d: " + text(ch.early) + " -> " + text(ch.late), above(ch.late, ch.early)));
    }
    c.parts.push_back(plainPart("late means apart between neighbouring cut-offs",
                                apart(lates[0], lates[1]) && apart(lates[1], lates[2])));
    return c;
}

Claim c9(const ClaimInputs& in) {
    Claim c{"C9", "at 3 % N5, N6 grow, N2, N3, N4 fall, N1 about constant; early packings dominated by N3, N4; N2 sizeable",
            "Fig. 5 (d_c = 1.04 d): N_c^(p) at t = 0 against the last fifth's mean; grow or fall beyond their errors; "
            "N1 about constant: it moves by less than 0.02; dominated: N3 and N4 the two largest at t = 0; sizeable: N2 "
            "at least 0.05 at t = 0",
            {}, ""};
    const Block* b = blockOf(in, "fig5");
    if (!b) {
        c.whyUntested = "no data of Fig. 5";
        return c;
    }
    std::map<int, Change> ch;
    for (int p = 1; p <= 6; ++p) ch[p] = changeOf(*b, "n" + std::to_string(p));
    auto says = [&](int p) { return "N" + std::to_string(p) + " " + text(ch[p].early) + " -> " + text(ch[p].late); };
    c.parts.push_back(plainPart(says(5) + ", " + says(6) + " grow", above(ch[5].late, ch[5].early) && above(ch[6].late, ch[6].early)));
    c.parts.push_back(plainPart(says(2) + ", " + says(3) + ", " + says(4) + " fall",
                                above(ch[2].early, ch[2].late) && above(ch[3].early, ch[3].late) && above(ch[4].early, ch[4].late)));
    c.parts.push_back(plainPart(says(1) + " about constant", std::fabs(ch[1].late.value - ch[1].early.value) < 0.02));
    std::vector<int> order = {1, 2, 3, 4, 5, 6};
    std::sort(order.begin(), order.end(), [&](int a, int q) { return ch[a].early.value > ch[q].early.value; });
    c.parts.push_back(plainPart("the largest at t = 0: N" + std::to_string(order[0]) + ", N" + std::to_string(order[1]),
                                std::set<int>{order[0], order[1]} == std::set<int>{3, 4}));
    c.parts.push_back(plainPart("N2 at t = 0 " + text(ch[2].early), ch[2].early.value >= 0.05));
    return c;
}

Claim c10(const ClaimInputs& in) {
    Claim c{"C10", "arches form by themselves; at low intensity an arch lasts many taps, at high intensity they come and go",
            "make arches (data/arches: grains A, 8 runs of 100 taps at each intensity, arches of taps 50-100): the share s "
            "of arches that survive a tap (matched after it with a Jaccard overlap >= 1/2; mean lifetime 1 / (1 - s) "
            "taps) and their mean best overlap J, lowest against highest intensity",
            {}, ""};
    if (in.arches.size() < 2) {
        c.whyUntested = "no arch persistence at two intensities or more (make arches measures it, data/arches)";
        return c;
    }
    const ArchLives &low = in.arches.front(), &high = in.arches.back();
    std::string all;
    for (const ArchLives& a : in.arches)
        all += (all.empty() ? "" : "; ") + text(a.xi) + " %: s = " + text(a.survived) + " (lifetime " +
               text(1.0 / (1.0 - a.survived.value), 3) + " taps), J = " + text(a.overlap);
    c.parts.push_back({"an arch outlives a tap more often at " + text(low.xi) + " % than at " + text(high.xi) +
                           " % (" + all + ")",
                       above(low.survived, high.survived), {}, {}});
    c.parts.push_back({"and changes less over one: J at " + text(low.xi) + " % above J at " + text(high.xi) + " %",
                       above(low.overlap, high.overlap), {}, {}});
    return c;
}

// P(v) has a peak at v when the bin holding v exceeds both bins two away from it beyond their errors.
bool peakAt(const Block& b, double v) {
    const auto& lo = b.column("v_lo");
    if (lo.size() < 6) return false;
    const double width = lo[1] - lo[0];
    const long k = static_cast<long>(std::floor((v - lo[0]) / width + 1e-9));
    if (k < 2 || k + 2 >= static_cast<long>(lo.size())) return false;
    const Estimate at = cell(b, "count", k), left = cell(b, "count", k - 2), right = cell(b, "count", k + 2);
    return above(at, left) && above(at, right);
}
const double kHexagonal = std::sqrt(3.0) / M_PI - 0.5, kSquare = 2.0 / M_PI - 0.5;

Claim c11(const ClaimInputs& in) {
    Claim c{"C11", "the stationary P(v) depends strongly on the intensity, narrows as the density grows, and has two peaks "
                   "at the hexagonal and square values at every intensity (1-5 %)",
            "Fig. 7: the tail constant v0_pore apart beyond its errors between the weakest and strongest intensity; "
            "narrows as the density grows: v0 against the last-fifth rho of A has a slope below 0 beyond its error; "
            "a peak at v: the bin holding v above both bins two away beyond their errors (hexagonal sqrt(3)/pi - 1/2, "
            "square 2/pi - 1/2)",
            {}, ""};
    const Block* v0 = blockOf(in, "fig7/v0.tsv");
    if (!v0) {
        c.whyUntested = "no data of Fig. 7";
        return c;
    }
    const auto& xi = v0->column("xi");
    const auto& value = v0->column("v0_pore (v_d)");
    const auto& error = v0->column("v0_pore_error (v_d)");
    if (xi.size() < 2) {
        c.whyUntested = "Fig. 7 has fewer than two intensities";
        return c;
    }
    c.parts.push_back(plainPart("v0 " + text(Estimate{value.front(), error.front()}) + " at " + text(100 * xi.front()) +
                                    " %, " + text(Estimate{value.back(), error.back()}) + " at " + text(100 * xi.back()) + " %",
                                apart(Estimate{value.front(), error.front()}, Estimate{value.back(), error.back()})));
    std::vector<double> rho;
    std::vector<Estimate> v;
    for (std::size_t i = 0; i < xi.size(); ++i)
        for (const auto* s : scenesOf(in, "A"))
            if (std::fabs(s->xi - 100 * xi[i]) < 1e-9 && known(s->lastFifth)) {
                rho.push_back(s->lastFifth.value);
                v.push_back({value[i], error[i]});
            }
    const Estimate slope = slopeOf(rho, v);
    c.parts.push_back(plainPart("slope of v0 against rho " + text(slope), known(slope) && -slope.value > 2 * errorOf(slope)));
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < xi.size(); ++i) {
        const std::string name = "fig7/" + text(100 * xi[i]) + ".tsv";
        const Block* h = blockOf(in, name);
        if (!h) throw InputError("Fig. 7's data has no block " + name + " beside its v0");
        if (!peakAt(*h, kHexagonal)) missing.push_back("hexagonal at " + text(100 * xi[i]) + " %");
        if (!peakAt(*h, kSquare)) missing.push_back("square at " + text(100 * xi[i]) + " %");
    }
    c.parts.push_back(plainPart(missing.empty() ? "both peaks at every intensity" : "no peak: " + join(missing, ", "),
                                missing.empty()));
    return c;
}

Claim c12(const ClaimInputs& in) {
    Claim c{"C12", "the tail of P(v) shrinks during compaction: v0 falls, and the stationary v0 depends on xi^(1/2)",
            "Fig. 8's inset: v0_pore at its first tap against its last beyond their errors; Fig. 7's inset: the slope "
            "of v0 against xi^(1/2) beyond its error (the exponential tail is the estimator's premise, not tested)",
            {}, ""};
    const Block* t = blockOf(in, "fig8/v0.tsv");
    const Block* s = blockOf(in, "fig7/v0.tsv");
    if (!t || !s) {
        c.whyUntested = "no data of Figs. 7-8";
        return c;
    }
    const auto& v = t->column("v0_pore (v_d)");
    const auto& e = t->column("v0_pore_error (v_d)");
    const auto& tap = t->column("tap");
    if (v.size() < 2) {
        c.whyUntested = "Fig. 8's inset has fewer than two taps";
        return c;
    }
    c.parts.push_back(plainPart("v0 " + text(Estimate{v.front(), e.front()}) + " at tap " + text(tap.front()) + ", " +
                                    text(Estimate{v.back(), e.back()}) + " at tap " + text(tap.back()),
                                above(Estimate{v.front(), e.front()}, Estimate{v.back(), e.back()})));
    std::vector<double> x;
    std::vector<Estimate> y;
    for (std::size_t i = 0; i < s->column("xi").size(); ++i) {
        x.push_back(std::sqrt(100 * s->column("xi")[i]));
        y.push_back({s->column("v0_pore (v_d)")[i], s->column("v0_pore_error (v_d)")[i]});
    }
    const Estimate slope = slopeOf(x, y);
    c.parts.push_back(plainPart("slope of the stationary v0 against xi^(1/2) " + text(slope),
                                known(slope) && std::fabs(slope.value) > 2 * errorOf(slope)));
    return c;
}

// The state `name` (A1, A2) of a states block: its tap.
double stateTap(const Block& b, const std::string& name) {
    const auto& states = b.text("state");
    for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i] == name) return b.column("tap")[i];
    return NAN;
}
// rho(t + k) - rho(t) of a mean rho(t) block, the mean over k = 1..span
Estimate stepAfter(const Block& b, double t, int span) {
    const long i = rowOf(b, "tap", t);
    if (i < 0) return {};
    const Estimate at = cell(b, "rho", i);
    Estimate after = meanOverRows(b, "rho", static_cast<std::size_t>(i) + 1, static_cast<std::size_t>(i) + span);
    return difference(after, at);
}

Claim c13(const ClaimInputs& in) {
    Claim c{"C13", "after a drop of the intensity the compaction rate rises for a few taps; after a rise the packing "
                   "dilates; then constant tapping's rate returns",
            "Fig. 9: the mean rho over the 5 taps after the switch minus rho at the switch, against the same on the "
            "constant curve of the new intensity from the tap of equal density (A2); (a) after 3 -> 0.5 % the "
            "switched step above the constant one beyond their errors; (b) after 0.5 -> 3 % the switched step below "
            "0 beyond its error; (c) at the last tap each switched curve within errors of the constant one",
            {}, ""};
    const Block *sa = blockOf(in, "memory/A-switch-3-to-0.5.tsv"), *sb = blockOf(in, "memory/A-switch-0.5-to-3.tsv"),
                *ca = blockOf(in, "memory/A-xi0.5.tsv"), *cb = blockOf(in, "memory/A-xi3.tsv"),
                *ta = blockOf(in, "memory/a.states.tsv"), *tb = blockOf(in, "memory/b.states.tsv");
    if (!sa || !sb || !ca || !cb || !ta || !tb) {
        c.whyUntested = "no data of Fig. 9";
        return c;
    }
    const Estimate drop = stepAfter(*sa, stateTap(*ta, "A1"), 5), dropConstant = stepAfter(*ca, stateTap(*ta, "A2"), 5);
    c.parts.push_back(plainPart("after 3 -> 0.5 %: " + text(drop) + " against " + text(dropConstant), above(drop, dropConstant)));
    const Estimate rise = stepAfter(*sb, stateTap(*tb, "A1"), 5);
    c.parts.push_back(plainPart("after 0.5 -> 3 %: " + text(rise), above(Estimate{0, 0}, rise)));
    const auto last = [](const Block& b) { return cell(b, "rho", static_cast<long>(b.column("rho").size()) - 1); };
    c.parts.push_back(plainPart("last taps: " + text(last(*sa)) + " against " + text(last(*ca)) + "; " + text(last(*sb)) +
                                    " against " + text(last(*cb)),
                                !apart(last(*sa), last(*ca)) && !apart(last(*sb), last(*cb))));
    return c;
}

Claim c14(const ClaimInputs& in) {
    Claim c{"C14", "two packings of equal density and intensity reached differently (A1, A2) evolve differently: A1 "
                   "dilates, A2 compacts; they differ in connectivity and in P(v)",
            "Fig. 9(b): the mean rho over 3 taps after A1 (switched) and after A2 (constant 3 %) minus rho there, "
            "below and above 0 beyond their errors; connectivity (d_c = 1.02 d, Fig. 10) apart beyond their errors "
            "for some p; P(v) (Fig. 11): the sum over bins of the squared differences over their errors against "
            "chi^2 with as many degrees of freedom, apart where p < 0.01",
            {}, ""};
    const Block *sb = blockOf(in, "memory/A-switch-0.5-to-3.tsv"), *cb = blockOf(in, "memory/A-xi3.tsv"),
                *tb = blockOf(in, "memory/b.states.tsv"), *n1 = blockOf(in, "fig10"),
                *n2 = blockOf(in, "A2/connectivity.tsv"), *h1 = blockOf(in, "fig11/A1.tsv"), *h2 = blockOf(in, "fig11/A2.tsv");
    if (!sb || !cb || !tb || !n1 || !n2 || !h1 || !h2) {
        c.whyUntested = "no data of Figs. 9-11";
        return c;
    }
    const double a1 = stateTap(*tb, "A1"), a2 = stateTap(*tb, "A2");
    if (!std::isfinite(a2)) {
        c.whyUntested = "the constant curve never reaches A1's density (no A2)";
        return c;
    }
    const Estimate d1 = stepAfter(*sb, a1, 3), d2 = stepAfter(*cb, a2, 3);
    c.parts.push_back(plainPart("A1 (tap " + text(a1) + "): " + text(d1), above(Estimate{0, 0}, d1)));
    c.parts.push_back(plainPart("A2 (tap " + text(a2) + "): " + text(d2), above(d2, Estimate{0, 0})));
    std::vector<std::string> differ;
    for (int p = 1; p <= 6; ++p) {
        const std::string n = "n" + std::to_string(p);
        const Estimate x1 = cell(*n1, n, rowOf(*n1, "tap", a1)), x2 = cell(*n2, n, rowOf(*n2, "tap", a2));
        if (apart(x1, x2)) differ.push_back("N" + std::to_string(p) + " " + text(x1) + " / " + text(x2));
    }
    c.parts.push_back(plainPart(differ.empty() ? "no N_c^(p) apart" : "apart: " + join(differ, ", "), !differ.empty()));
    double chi2 = 0;
    int bins = 0;
    const auto& c1 = h1->column("count");
    for (std::size_t i = 0; i < c1.size() && i < h2->column("count").size(); ++i) {
        const Estimate x1 = cell(*h1, "count", static_cast<long>(i)), x2 = cell(*h2, "count", static_cast<long>(i));
        const double var = errorOf(x1) * errorOf(x1) + errorOf(x2) * errorOf(x2);
        if (!(var > 0)) continue;
        chi2 += (x1.value - x2.value) * (x1.value - x2.value) / var;
        ++bins;
    }
    const double p = bins ? gsl_cdf_chisq_Q(chi2, bins) : NAN;
    c.parts.push_back(plainPart("P(v): chi^2 " + text(chi2) + " over " + std::to_string(bins) + " bins, p = " + text(p, 2),
                                bins > 0 && p < 0.01));
    return c;
}

Claim c15(const ClaimInputs& in) {
    Claim c{"C15", "at a switch 0.5 -> 3 %, N5 and N6 drop quickly and N2, N3 rise, then the trends reverse",
            "Fig. 10 (d_c = 1.02 d): N_c^(p) at the switch against 3 taps later (quickly: beyond their errors), then "
            "3 taps later against the last fifth's mean (reversed: beyond their errors the other way)",
            {}, ""};
    const Block *b = blockOf(in, "fig10"), *tb = blockOf(in, "memory/b.states.tsv");
    if (!b || !tb) {
        c.whyUntested = "no data of Figs. 9-10";
        return c;
    }
    const long i = rowOf(*b, "tap", stateTap(*tb, "A1"));
    if (i < 0) {
        c.whyUntested = "Fig. 10 has no row at the switch";
        return c;
    }
    const auto n = b->column("tap").size();
    std::vector<std::string> first, then;
    bool quick = true, reversed = true;
    for (int p : {5, 6, 2, 3}) {
        const std::string col = "n" + std::to_string(p);
        const Estimate at = cell(*b, col, i), soon = cell(*b, col, i + 3),
                       late = meanOverRows(*b, col, n - (n - 1) / 5 - 1, n - 1);
        const bool drops = p >= 5;
        quick = quick && (drops ? above(at, soon) : above(soon, at));
        reversed = reversed && (drops ? above(late, soon) : above(soon, late));
        first.push_back("N" + std::to_string(p) + " " + text(at) + " -> " + text(soon));
        then.push_back("N" + std::to_string(p) + " -> " + text(late));
    }
    c.parts.push_back(plainPart(join(first, ", "), quick));
    c.parts.push_back(plainPart(join(then, ", "), reversed));
    return c;
}

Claim c16(const ClaimInputs& in) {
    Claim c{"C16", "few disks (under 1 %) are stopped by the detachment criterion; most stop by the energy rule",
            "the disks stopped outright per tap (the detachment's last resort: the rest stop by the energy rule), "
            "against 1 % of the scene's disks, every scene of Figs. 1-2",
            {}, ""};
    double worst = 0;
    std::string where;
    int n = 0;
    for (const auto& row : in.stopping)
        for (const auto& s : in.scenes)
            if (s.name == row.scene && s.disks > 0) {
                ++n;
                const double share = row.stoppedOutrightPerTap / s.disks;
                if (share >= worst) {
                    worst = share;
                    where = label(s);
                }
            }
    if (!n) {
        c.whyUntested = "no table of the stopping paths";
        return c;
    }
    c.parts.push_back(plainPart("at most " + text(100 * worst, 2) + " % of the disks per tap (" + where + ")", worst < 0.01));
    return c;
}

Claim c17(const ClaimInputs& in) {
    Claim c{"C17", "first packings of the less dissipative grains (B) are denser",
            "rho at t = 0 (the measured rho_0 of Eq. 6) of B above A's beyond their errors at every shared intensity",
            {}, ""};
    std::vector<std::string> pairs;
    bool all = true;
    const auto shared = sharedIntensities(in, &SceneResult::rho0);
    for (const auto& [a, b] : shared) {
        pairs.push_back(text(a->xi) + " %: " + text(a->rho0) + " / " + text(b->rho0));
        all = all && above(b->rho0, a->rho0);
    }
    if (shared.empty()) {
        c.whyUntested = "no intensity with scenes of both grains";
        return c;
    }
    c.parts.push_back(plainPart("A / B: " + join(pairs, ", "), all));
    return c;
}

Claim c18(const ClaimInputs& in) {
    Claim c{"C18", "Gaussian instead of uniform kicks give quantitatively very similar results",
            "the uncertainty budget's Gaussian kick: it moves no headline number (a shift beyond the number's own "
            "error and twice the shift's error)",
            {}, ""};
    std::vector<std::string> moved, all;
    for (const auto& row : in.budget)
        if (row.choice.rfind("Gaussian kick", 0) == 0 && std::isfinite(row.shift)) {
            all.push_back(row.number);
            if (std::fabs(row.shift) > row.ownError && std::fabs(row.shift) > 2 * row.shiftError)
                moved.push_back(row.number + " " + text(row.shift, 3) + " ± " + text(row.shiftError, 2));
        }
    if (all.empty()) {
        c.whyUntested = "the budget among the inputs measures no Gaussian kick";
        return c;
    }
    c.parts.push_back(plainPart(std::to_string(all.size()) + " numbers measured" +
                                    (moved.empty() ? ", none moved" : "; moved: " + join(moved, ", ")),
                                moved.empty()));
    return c;
}

}  // namespace

std::vector<ClaimRow> evaluateClaims(const ClaimInputs& in) {
    const Values ours = budgetNames(in);
    const std::vector<Claim> claims = {c1(in),       c2(in),       c3(in, ours), c4(in, ours), c5(in, ours), c6(in, ours),
                                       c7(in),       c8(in),       c9(in),       c10(in),        c11(in),      c12(in),
                                       c13(in),      c14(in),      c15(in),      c16(in),      c17(in),      c18(in)};
    std::vector<ClaimRow> rows;
    for (const auto& c : claims) rows.push_back(rowOf(in, ours, c));
    return rows;
}

std::vector<SteadyRow> steadyTable(const ClaimInputs& in) {
    std::vector<SteadyRow> rows;
    for (const auto& s : in.scenes) {
        SteadyRow r{s.name, "—", "—", text(s.lastFifth), text(s.rhoInf), "—"};
        if (s.hasPlateau) {
            r.plateauTap = std::to_string(s.plateau.tap);
            r.plateau = text(Estimate{s.plateau.level, s.plateau.levelError});
            r.creep = text(Estimate{100 * s.plateau.slope, 100 * s.plateau.slopeError});
        }
        rows.push_back(r);
    }
    return rows;
}

}  // namespace tapsim
