// Re-settling under gravity by event-driven molecular dynamics (MODEL.md,
// "Event-driven dynamics" and "Stopping rules").
//
// Units: L = m = g = 1, time sqrt(L/g). The container has a floor at y = 0,
// side walls at x = 0 and x = width, and an open top.
#pragma once

#include <cstdint>
#include <vector>

#include "Grains.h"
#include "Vec2.h"

namespace tapsim {

// Positions (L), velocities (sqrt(gL)) and spins (sqrt(g/L)) of N disks.
struct DiskSet {
    std::vector<Vec2> position, velocity;
    std::vector<double> spin;
    explicit DiskSet(std::vector<Vec2> positions = {})
        : position(std::move(positions)), velocity(position.size()), spin(position.size(), 0.0) {}
    int size() const { return static_cast<int>(position.size()); }
};

// When a disk counts as at rest, and how runs of collisions at vanishing
// intervals (Zeno runs) are ended. Energies in m g L, times in sqrt(L/g).
struct StoppingRules {
    // Energy rule: a disk stops when its translational and rotational kinetic
    // energies, read just after each collision, stayed below these thresholds
    // in its last `quietCollisions` collisions.
    double energyTranslational = 5e-5;
    double energyRotational = 1e-6;
    int quietCollisions = 10;
    // Zeno rule (our reading of the study's detachment): a disk whose last
    // `zenoCollisions` collisions, with any partners, span less than
    // `zenoSpan` is in a Zeno run. The first time in a run, if all those
    // collisions were with one immovable body (floor, wall or stopped disk),
    // it is detached: moved away from that body by at most detachMove * d, no
    // closer to anything else than to it, its speed lowered so that its total
    // energy does not rise. Otherwise (and when no such move exists) its
    // velocity and spin are divided by 3. A run ends at the first interval
    // between two collisions of the disk that is at least zenoSpan; after
    // `maxSlowdowns` slow-downs in one run the disk is stopped outright (the
    // last resort the study reports for under 1% of the disks).
    double zenoSpan = 1e-3;
    int zenoCollisions = 10;
    double detachMove = 0.1414213562373095;  // sqrt(2)/10, in units of d
    int maxSlowdowns = 30;
    // Settling gives up after this many events (a diagnosis, never a hang).
    std::int64_t eventBudget = 50'000'000;
};

struct SettleStats {
    std::int64_t events = 0;              // events taken from the calendar (all kinds)
    std::int64_t diskCollisions = 0;      // moving disk with moving disk
    std::int64_t obstacleCollisions = 0;  // moving disk with stopped disk
    std::int64_t wallCollisions = 0;      // floor and side walls
    std::int64_t cellCrossings = 0;
    std::int64_t stalePredictions = 0;  // events found out of date when they came up
    std::int64_t zenoSlowdowns = 0;
    std::int64_t detachments = 0;
    int stoppedByEnergy = 0;
    int stoppedOutright = 0;  // last resort of the Zeno rule
    double maxOverlap = 0;    // largest overlap seen at a contact, in L (>= 0)
    double duration = 0;      // simulated time until the last disk stopped
    bool atRest = false;      // false: the event budget ran out first
    int stillMoving = 0;      // disks moving when settling ended
    std::int64_t collisions() const { return diskCollisions + obstacleCollisions + wallCollisions; }
};

struct Container {
    double width = 1.0;
};

// Lets every disk fly, collide and come to rest. On return with atRest, all
// velocities and spins are zero and positions hold the static packing. With
// atRest false the state is where the budget ran out (moving disks included).
// checkEveryEvent (for tests on small N): after every event verify by brute
// force over all pairs that nothing overlaps by more than 1e-9 d and that no
// contact comes before the calendar's next event; throws std::logic_error if not.
SettleStats settleUntilAtRest(DiskSet& disks, double d, const Container& box, const Grains& grains,
                              const StoppingRules& rules, bool checkEveryEvent = false);

}  // namespace tapsim
