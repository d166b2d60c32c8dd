// When a disk counts as at rest, and how runs of collisions at vanishing
// intervals (Zeno runs) are ended (paper/model.md, "Stopping rules"): the
// study's detachment rule, acting only on runs of more than detachCollisions
// consecutive collisions with one immovable body at intervals below tau_tr,
// plus a safety net with a much shorter span for the runs the study is
// silent about (moving or alternating partners). Kept apart
// from the event loop so that each can be read, tested and converged on its
// own. The settler reports every collision of a moving
// disk to a StoppingBook and carries out the action it returns.
//
// Units: energies in m g L, times in sqrt(L/g), lengths in d where stated.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace tapsim {

// How tau_tr, the study's threshold on the interval between two bounces, is read.
enum class TauTrReading : std::uint8_t {
    Fixed,        // tau_tr = tauTr
    RunningMean,  // tau_tr = tauTrFactor x the running mean of the long intervals (StoppingBook)
};

struct StoppingRules {
    // Energy rule (the study's): a disk stops when its translational and
    // rotational kinetic energies, read just after each collision, stayed
    // below these thresholds in its last `quietCollisions` collisions.
    double energyTranslational = 5e-5;
    double energyRotational = 1e-6;
    int quietCollisions = 10;

    // -- the study's detachment rule --
    TauTrReading tauTrReading = TauTrReading::RunningMean;
    double tauTr = 1e-3;        // sqrt(L/g), the Fixed reading
    double tauTrFactor = 0.1;   // the RunningMean reading's multiplier, in (0, 0.5]
    int detachCollisions = 10;  // the rule fires on the (detachCollisions + 1)-th collision
    // The safety net: netCollisions collisions within netSpan, unless they
    // are the study rule's (all with one immovable body, or in a run it is
    // already ending).
    double netSpan = 1e-6;
    int netCollisions = 10;

    // -- shared by the rule and the net --
    double detachMove = 0.1414213562373095;  // sqrt(2)/10: the largest detachment move, in d
    // Slow-downs by 3 in one run after which a disk is stopped outright (the
    // study's last resort, "if that cannot be reached").
    int maxSlowdowns = 30;

    // Settling gives up after this many events (a diagnosis, never a hang).
    std::int64_t eventBudget = 50'000'000;
};

// What the settler must do to a disk just after one of its collisions.
enum class StopAction : std::uint8_t {
    Continue,        // nothing: the disk flies on
    StopByEnergy,    // energy rule: make it immovable
    Detach,          // move it away from the immovable body it hit; if there is no room, SlowDown
    SlowDown,        // divide its velocity and spin by 3 (the study's rule)
    NetSlowDown,     // the same, by the safety net
    StopOutright,    // the study's last resort: make it immovable
    NetStopOutright, // the safety net's last resort
};

// Collisions spent in the Zeno runs each rule acted on, from the first
// collision of the run to its end (an interval at least the rule's
// threshold, or the disk's stop).
struct ZenoRunCosts {
    std::int64_t studyCollisions = 0;
    std::int64_t netCollisions = 0;
};

// The per-disk bookkeeping of the rules over one settling phase (one call of
// settleUntilAtRest): created with the phase, so the running mean of tau_tr
// starts afresh in every phase.
class StoppingBook {
public:
    StoppingBook(int n, const StoppingRules& rules);

    // Disk i, moving, has just collided at time `now` with `partner` (a disk
    // index or a negative wall code; `immovable` for walls, floor and stopped
    // disks); eTrans and eRot are its kinetic energies just after the
    // collision. Returns what must happen to it.
    StopAction afterCollision(int i, double now, int partner, bool immovable, double eTrans, double eRot);

    // Disk i was made immovable (by whatever rule): closes its runs.
    void stopped(int i);

    // tau_tr now (0 while the RunningMean reading has seen no interval).
    double tauTr() const;
    const ZenoRunCosts& costs() const { return costs_; }

private:
    // A Zeno run a rule is ending: it lasts while the disk's intervals stay
    // below the rule's threshold.
    struct EndingRun {
        bool active = false;
        int slowdowns = 0;              // slow-downs in this run
        std::int64_t collisions = 0;    // collisions of the run, from its first
        void start(std::int64_t firstCollisions) { *this = {true, 0, firstCollisions}; }
        void note() { collisions += active ? 1 : 0; }
        // Ends the run; the collisions it cost (0 if none was active).
        std::int64_t end() { const auto c = active ? collisions : 0; *this = {}; return c; }
    };
    struct History {
        double lastCollision = -1.0;
        int lastPartner = std::numeric_limits<int>::min();
        int quiet = 0;        // consecutive collisions below both energy thresholds
        int chain = 0;        // the study's rule: consecutive collisions with one immovable body at short intervals
        EndingRun study;      // the study's rule
        EndingRun net;        // the safety net
        int ringSize = 0, ringHead = 0;  // the net's ring of collision times
    };

    StopAction study(int i, History& h, double now, double interval, int partner, bool immovable);
    // Pushes `now` into disk i's ring of the last `size` collision times;
    // true when the ring is full and spans less than `span`.
    bool ringSpansLess(int i, History& h, double now, int size, double span);

    StoppingRules rules_;
    std::vector<History> history_;
    std::vector<double> ring_;
    int ringLength_;
    double longSum_ = 0;  // RunningMean: the intervals at least tau_tr seen so far
    std::int64_t longCount_ = 0;
    ZenoRunCosts costs_;
};

}  // namespace tapsim
