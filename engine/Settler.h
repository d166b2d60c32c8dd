// Re-settling under gravity by event-driven molecular dynamics
// (paper/model.md, "Event-driven dynamics" and "Stopping rules").
//
// Units: L = m = g = 1, time sqrt(L/g). The container (engine/Geometry.h)
// has a floor at y = 0, flat or with a row of fixed disks, plane or periodic
// sides at x = 0 and x = width, and an open top.
#pragma once

#include <cstdint>
#include <vector>

#include "Dynamics.h"
#include "Geometry.h"
#include "Grains.h"
#include "StoppingRules.h"
#include "Vec2.h"

namespace tapsim {

// Positions (L), velocities (sqrt(gL)), spins (sqrt(g/L)), bodies (mass,
// radius, moment of inertia) and species (an index into the scene's, 0 for
// equal disks) of N disks.
struct DiskSet {
    std::vector<Vec2> position, velocity;
    std::vector<double> spin;
    std::vector<Body> body;
    std::vector<int> species;
    DiskSet() = default;
    // Disks at rest with the given bodies and species.
    DiskSet(std::vector<Vec2> positions, std::vector<Body> bodies, std::vector<int> kinds)
        : position(std::move(positions)), velocity(position.size()), spin(position.size(), 0.0),
          body(std::move(bodies)), species(std::move(kinds)) {}
    // Disks at rest, all homogeneous of mass 1 and diameter d.
    DiskSet(std::vector<Vec2> positions, double d)
        : position(std::move(positions)), velocity(position.size()), spin(position.size(), 0.0),
          body(position.size(), Body::homogeneous(1.0, 0.5 * d)), species(position.size(), 0) {}
    int size() const { return static_cast<int>(position.size()); }
};

struct SettleStats {
    std::int64_t events = 0;              // events taken from the calendar (all kinds)
    std::int64_t diskCollisions = 0;      // moving disk with moving disk
    std::int64_t obstacleCollisions = 0;  // moving disk with stopped disk
    std::int64_t wallCollisions = 0;      // floor and side walls
    std::int64_t shellExits = 0;          // a disk left its neighbourhood (its list was rebuilt)
    std::int64_t stalePredictions = 0;    // events found out of date when they came up
    // What each stopping path did (engine/StoppingRules.h): actions, the
    // disks they touched (each disk counted once per settling) and the
    // collisions spent in the Zeno runs each rule ended.
    std::int64_t zenoSlowdowns = 0;  // slow-downs by 3 of the study's rule
    std::int64_t detachments = 0;
    std::int64_t netSlowdowns = 0;   // slow-downs by 3 of the safety net
    int detachedDisks = 0, slowedDisks = 0, netSlowedDisks = 0;
    ZenoRunCosts zenoRunCosts;
    int stoppedByEnergy = 0;
    int stoppedOutright = 0;  // last resort of the study's rule
    int netStopped = 0;       // last resort of the safety net
    double maxOverlap = 0;    // largest overlap seen at a contact, in L (>= 0)
    double duration = 0;      // simulated time until the last disk stopped
    bool atRest = false;      // false: the event budget ran out first
    int stillMoving = 0;      // disks moving when settling ended
    std::int64_t collisions() const { return diskCollisions + obstacleCollisions + wallCollisions; }
};

// The engine's numerical parameters: they change no physics, only the
// roundoff of the results and the cost.
struct Numerics {
    // Each moving disk keeps the list of disks it could touch while both stay
    // in their neighbourhoods: squares of side `shell` x the largest diameter
    // around where they were when their lists were last built. Chosen by
    // measurement (engine_bench --shell, instructions per collision under
    // callgrind, grains A at 3 % / B at 0.1 %): 0.05: 2495 / 2540; 0.1: 2412 /
    // 2462; 0.15: 2414 / 2458; 0.25: 2434 / 2472. The middle of that flat
    // optimum: smaller shells rebuild more often, larger ones list more disks.
    double shell = 0.15;
    // For tests on small N: after every event verify by brute force over all
    // pairs that nothing overlaps by more than 1e-9 d, that no contact comes
    // before the calendar's next event, that every moving disk is inside its
    // neighbourhood and that the lists hold every pair that could touch;
    // throws std::logic_error if not.
    bool checkEveryEvent = false;
};

// Lets every disk fly, collide and come to rest; the fixed disks of a rough
// floor take part as immovable bodies. On return with atRest, all velocities
// and spins are zero and positions hold the static packing (x in [0, width)
// between periodic sides). With atRest false the state is where the budget
// ran out (moving disks included).
SettleStats settleUntilAtRest(DiskSet& disks, const Geometry& box, const Grains& grains,
                              const StoppingRules& rules, const Numerics& numerics = {});

}  // namespace tapsim
