// The stopping rules (engine/StoppingRules.h) as statements about sequences
// of collisions fed by hand, then on a standard tap of grains A at 3 %: the
// study's last resort stays under its 1 % and every disk is stopped by a
// counted path.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "StoppingRules.h"
#include "TapCycle.h"

using namespace tapsim;

namespace {

constexpr int kFloor = -1;
constexpr double kLoud = 1.0;  // a kinetic energy far above E_tr: the energy rule never fires

StoppingRules studyRules() {
    StoppingRules r;
    r.tauTrReading = TauTrReading::Fixed;
    r.tauTr = 1e-3;
    r.netSpan = 1e-6;
    return r;
}

// Feeds disk 0 collisions with `partner` at the given times; returns the actions.
std::vector<StopAction> feed(StoppingBook& book, const std::vector<double>& times, int partner, bool immovable) {
    std::vector<StopAction> out;
    for (double t : times) out.push_back(book.afterCollision(0, t, partner, immovable, kLoud, kLoud));
    return out;
}

std::vector<double> evenly(double from, double step, int n) {
    std::vector<double> t;
    for (int k = 0; k < n; ++k) t.push_back(from + step * k);
    return t;
}

}  // namespace

TEST_CASE("the study's rule: more than ten short bounces on one immovable body detach the disk") {
    StoppingBook book(1, studyRules());
    // the first collision has no interval; then 10 intervals of 1e-4 < tau_tr:
    // the chain reaches 11 collisions at the 11th
    const auto a = feed(book, evenly(1.0, 1e-4, 11), kFloor, true);
    for (int k = 0; k < 10; ++k) CHECK(a[k] == StopAction::Continue);
    CHECK(a[10] == StopAction::Detach);
    // intervals still short after the detachment: a slow-down each
    const auto b = feed(book, evenly(1.0 + 1.1e-3, 1e-4, 3), kFloor, true);
    CHECK(b == std::vector<StopAction>(3, StopAction::SlowDown));
    // an interval of at least tau_tr ends the run; the collisions it cost are counted
    CHECK(book.afterCollision(0, 2.0, kFloor, true, kLoud, kLoud) == StopAction::Continue);
    CHECK(book.costs().studyCollisions == 11 + 3);
    CHECK(book.costs().netCollisions == 0);
}

TEST_CASE("the study's rule: ten short bounces are not more than ten; a long interval or another body breaks the chain") {
    StoppingBook book(1, studyRules());
    for (auto act : feed(book, evenly(1.0, 1e-4, 10), kFloor, true)) CHECK(act == StopAction::Continue);
    // a long interval: the chain starts again from this collision
    for (auto act : feed(book, evenly(1.1, 1e-4, 10), kFloor, true)) CHECK(act == StopAction::Continue);
    // another immovable body (the left wall) in between: the chain restarts there
    CHECK(book.afterCollision(0, 1.1 + 9.5e-4, -2, true, kLoud, kLoud) == StopAction::Continue);
    for (auto act : feed(book, evenly(1.1 + 1e-3, 1e-4, 9), kFloor, true)) CHECK(act == StopAction::Continue);
}

TEST_CASE("the study's rule never watches moving partners; the safety net ends their runs, at its own span") {
    StoppingBook book(1, studyRules());
    // moving partner 7, intervals of 1e-4: below tau_tr but above the net's span
    for (auto act : feed(book, evenly(1.0, 1e-4, 40), 7, false)) CHECK(act == StopAction::Continue);
    // intervals of 1e-8: 10 collisions span 9e-8 < 1e-6, the net slows down
    const auto a = feed(book, evenly(2.0, 1e-8, 10), 7, false);
    for (int k = 0; k < 9; ++k) CHECK(a[k] == StopAction::Continue);
    CHECK(a[9] == StopAction::NetSlowDown);
    CHECK(book.afterCollision(0, 3.0, 7, false, kLoud, kLoud) == StopAction::Continue);
    CHECK(book.costs().netCollisions == 10);
    CHECK(book.costs().studyCollisions == 0);
}

TEST_CASE("the safety net never acts on a run the study's rule covers") {
    StoppingRules r = studyRules();
    r.detachCollisions = 100;  // the study's rule would fire only at the 101st bounce
    StoppingBook book(1, r);
    // bounces at 1e-8 on the floor: a chain of the study's kind, so the net stays out
    for (auto act : feed(book, evenly(1.0, 1e-8, 100), kFloor, true)) CHECK(act == StopAction::Continue);
    CHECK(book.afterCollision(0, 1.0 + 100e-8, kFloor, true, kLoud, kLoud) == StopAction::Detach);
}

TEST_CASE("after maxSlowdowns slow-downs in one run a disk is stopped outright") {
    StoppingRules r = studyRules();
    r.maxSlowdowns = 3;
    StoppingBook book(1, r);
    feed(book, evenly(1.0, 1e-4, 11), kFloor, true);  // detached at the 11th
    const auto a = feed(book, evenly(1.0 + 11e-4, 1e-4, 4), kFloor, true);
    CHECK(a == std::vector<StopAction>{StopAction::SlowDown, StopAction::SlowDown, StopAction::SlowDown,
                                       StopAction::StopOutright});
}

TEST_CASE("the energy rule: ten quiet collisions in a row stop a disk, a loud one starts the count again") {
    StoppingBook book(1, studyRules());
    const double quietT = 1e-6, quietR = 1e-8;
    for (int k = 0; k < 9; ++k) CHECK(book.afterCollision(0, 1.0 + k, 5, false, quietT, quietR) == StopAction::Continue);
    CHECK(book.afterCollision(0, 10.0, 5, false, kLoud, quietR) == StopAction::Continue);
    for (int k = 0; k < 9; ++k) CHECK(book.afterCollision(0, 11.0 + k, 5, false, quietT, quietR) == StopAction::Continue);
    CHECK(book.afterCollision(0, 20.0, 5, false, quietT, quietR) == StopAction::StopByEnergy);
}

TEST_CASE("the running-mean reading of tau_tr is not dragged down by a Zeno run") {
    StoppingRules r = studyRules();
    r.tauTrReading = TauTrReading::RunningMean;
    r.tauTrFactor = 0.1;
    StoppingBook book(2, r);
    CHECK(book.tauTr() == 0.0);  // nothing seen yet: the rule cannot fire
    // disk 1 flies between collisions 0.01 apart: tau_tr settles at 0.1 x 0.01
    for (int k = 0; k < 100; ++k) book.afterCollision(1, 0.01 * k, 9, false, kLoud, kLoud);
    CHECK(book.tauTr() == doctest::Approx(1e-3).epsilon(1e-12));
    // disk 0 bounces 1000 times at 1e-5 on the floor: none of these intervals counts
    const auto a = feed(book, evenly(5.0, 1e-5, 1000), kFloor, true);
    CHECK(book.tauTr() == doctest::Approx(1e-3).epsilon(1e-12));
    CHECK(a[10] == StopAction::Detach);
}

TEST_CASE("a standard tap of grains A at 3 %: outright stops under 1 %, every disk stopped by a counted path") {
    Scene s;
    s.grains = {0.6, 0.4, 0.5, 0.02};
    s.intensity = {{0, 0.03}};
    s.stopping.eventBudget = 20'000'000;
    DiskSet disks;
    const auto seed = runSeed(106, 0);
    for (int tap = -1; tap <= 2; ++tap) {
        CAPTURE(tap);
        const SettleStats st = tap < 0 ? settleFromInsertion(disks, s, seed) : applyTap(disks, s, seed, tap);
        REQUIRE(st.atRest);
        CHECK(st.stoppedByEnergy + st.stoppedOutright + st.netStopped == s.N);
        CHECK(st.stoppedOutright + st.netStopped < s.N / 100);  // the study: "fewer than about 1 %"
        // the rule and the net both act in a tap of this size, and each
        // touched disk was acted on at least once
        CHECK(st.detachments >= st.detachedDisks);
        CHECK(st.detachedDisks > 0);
        CHECK(st.zenoSlowdowns >= st.slowedDisks);
        CHECK(st.netSlowdowns >= st.netSlowedDisks);
        CHECK(st.zenoRunCosts.studyCollisions >= 11 * st.detachedDisks);
        CHECK(st.zenoRunCosts.netCollisions >= s.stopping.netCollisions * st.netSlowedDisks);
        CHECK(st.zenoRunCosts.studyCollisions + st.zenoRunCosts.netCollisions < st.collisions());
    }
}

TEST_CASE("a tap that once gave NaN: contacts that do not approach exchange no impulse (A, 3 %, tau_tr 1e-4)") {
    // Tap 147 of run 3 of data/convergence/A-xi3-fixed-0.1 (quick scale),
    // from its packing at tap 146: before the collision rule refused
    // non-approaching contacts, a slowed-down disk touching a stopped one
    // with n.v >= 0 got eps of a negative speed, NaN, and the tap failed.
    const auto doc = nlohmann::json::parse(readWholeFile(TAPSIM_TEST_DATA "/a3-tap146.json"));
    std::vector<Vec2> positions;
    for (const auto& p : doc.at("positions")) positions.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    Scene s;
    s.grains = {0.6, 0.4, 0.5, 0.02};
    s.intensity = {{0, 0.03}};
    s.stopping.tauTrReading = TauTrReading::Fixed;
    s.stopping.tauTr = 1e-4;
    DiskSet disks(positions, s.d);
    const SettleStats st = applyTap(disks, s, doc.at("seed").get<std::uint64_t>(), 147);
    REQUIRE(st.atRest);
    CHECK(st.stoppedByEnergy + st.stoppedOutright + st.netStopped == s.N);
    for (const auto& p : disks.position) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
}
