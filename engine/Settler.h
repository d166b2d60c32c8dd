// Re-settling under gravity by event-driven molecular dynamics (MODEL.md,
// "Event-driven dynamics" and "Stopping rules").
//
// Units: L = m = g = 1, time sqrt(L/g). The container has a floor at y = 0,
// side walls at x = 0 and x = width, and an open top.
#pragma once

#include <cstdint>
#include <vector>

#include "Grains.h"
#include "StoppingRules.h"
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

struct SettleStats {
    std::int64_t events = 0;              // events taken from the calendar (all kinds)
    std::int64_t diskCollisions = 0;      // moving disk with moving disk
    std::int64_t obstacleCollisions = 0;  // moving disk with stopped disk
    std::int64_t wallCollisions = 0;      // floor and side walls
    std::int64_t cellCrossings = 0;
    std::int64_t stalePredictions = 0;  // events found out of date when they came up
    // What each stopping path did (engine/StoppingRules.h): actions, the
    // disks they touched (each disk counted once per settling) and the
    // collisions spent in the Zeno runs each rule ended.
    std::int64_t zenoSlowdowns = 0;  // slow-downs by 3 of the study's rule (model 2: of its rule)
    std::int64_t detachments = 0;
    std::int64_t netSlowdowns = 0;   // slow-downs by 3 of the safety net (model 3)
    int detachedDisks = 0, slowedDisks = 0, netSlowedDisks = 0;
    ZenoRunCosts zenoRunCosts;
    int stoppedByEnergy = 0;
    int stoppedOutright = 0;  // last resort of the study's rule (model 2: of its rule)
    int netStopped = 0;       // last resort of the safety net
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
