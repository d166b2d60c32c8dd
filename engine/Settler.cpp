#include "Settler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "EventTree.h"
#include "FlightTimes.h"

namespace tapsim {

namespace {

// What a disk's next event is. Each disk has exactly one scheduled event.
enum class EventKind : std::uint8_t {
    None,        // stopped: nothing scheduled
    Disk,        // contact with disk `partner` (moving or stopped when predicted)
    Floor,       // contact with the floor y = 0
    LeftWall,    // contact with the wall x = 0
    RightWall,   // contact with the wall x = width
    CrossLeft,   // the centre leaves its cell through its left edge
    CrossRight,  // ... right edge
    CrossDown,   // ... lower edge
    CrossUp,     // ... upper edge
};

// Stopped neighbours gathered in one prediction before their quartics are
// solved (more are handled at once; a 3 x 3 block of cells of side >= d
// holds far fewer disks).
constexpr int kMaxNeighbours = 64;

// Partner codes of the bodies that are not disks (for the same-partner count).
constexpr int kFloorId = -1, kLeftWallId = -2, kRightWallId = -3;

// The state of one disk at its own local time t (Lubachevsky): position r,
// velocity v and spin w at time t; between events it flies a parabola.
struct Disk {
    Vec2 r, v;
    double w = 0, t = 0;
    std::uint32_t count = 0;  // bumped at every change of velocity: invalidates predictions
    int cell = 0, next = -1, prev = -1;  // cell list links
    bool stopped = false;
    // the scheduled event (its time lives in the EventTree)
    EventKind kind = EventKind::None;
    int partner = 0;
    std::uint32_t partnerCount = 0;
    int lastPartner = 0;  // the body of its last collision (disk index or wall code)
};

// Bits of Settler::touched_.
constexpr std::uint8_t kDetached = 1, kSlowed = 2, kNetSlowed = 4;

class Settler {
public:
    Settler(DiskSet& set, double d, const Container& box, const Grains& grains,
            const StoppingRules& rules, bool check)
        : set_(set), d_(d), width_(box.width), grains_(grains), rules_(rules), check_(check),
          n_(set.size()), disks_(n_), touched_(n_, 0), book_(n_, rules), tree_(std::max(n_, 1)) {
        inertia_ = kInertiaFactor * 0.25 * d * d;
        nx_ = std::max(1, static_cast<int>(std::floor(width_ / d)));
        if (width_ / nx_ <= d && nx_ > 1) --nx_;
        cellSize_ = width_ / nx_;
        double top = 0;
        for (const auto& p : set.position) top = std::max(top, p.y);
        ny_ = static_cast<int>(std::floor(top / cellSize_)) + 2;
        head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
        for (int i = 0; i < n_; ++i) {
            Disk& a = disks_[i];
            a.r = set.position[i];
            a.v = set.velocity[i];
            a.w = set.spin[i];
            insertIntoCell(i, cellOf(a.r));
        }
    }

    SettleStats run() {
        for (int i = 0; i < n_; ++i) predict(i);
        while (true) {
            const int i = tree_.first();
            const double t = tree_.firstTime();
            if (t == kNever) break;
            if (stats_.events >= rules_.eventBudget) break;
            ++stats_.events;
            now_ = t;
            execute(i);
            if (check_) checkState();
        }
        return finish();
    }

private:
    // ---- kinematics -------------------------------------------------------
    // Stopped disks are immovable (their v is zero and gravity is off).
    Vec2 positionNow(const Disk& a) const {
        if (a.stopped) return a.r;
        const double dt = now_ - a.t;
        return {a.r.x + a.v.x * dt, a.r.y + a.v.y * dt - 0.5 * dt * dt};
    }
    Vec2 velocityNow(const Disk& a) const {
        return a.stopped ? Vec2{} : Vec2{a.v.x, a.v.y - (now_ - a.t)};
    }
    void advance(Disk& a) {
        if (a.stopped) return;
        a.r = positionNow(a);
        a.v = velocityNow(a);
        a.t = now_;
    }

    // ---- cells ------------------------------------------------------------
    // Square cells of side >= d; the top row reaches up without bound, so a
    // disk can fly as high as it likes.
    int cellOf(Vec2 r) const {
        const int cx = std::clamp(static_cast<int>(std::floor(r.x / cellSize_)), 0, nx_ - 1);
        const int cy = std::clamp(static_cast<int>(std::floor(r.y / cellSize_)), 0, ny_ - 1);
        return cy * nx_ + cx;
    }
    void insertIntoCell(int i, int c) {
        Disk& a = disks_[i];
        a.cell = c;
        a.prev = -1;
        a.next = head_[c];
        if (a.next >= 0) disks_[a.next].prev = i;
        head_[c] = i;
    }
    void removeFromCell(int i) {
        Disk& a = disks_[i];
        if (a.prev >= 0) disks_[a.prev].next = a.next; else head_[a.cell] = a.next;
        if (a.next >= 0) disks_[a.next].prev = a.prev;
    }
    void moveToCell(int i, int c) {
        if (c == disks_[i].cell) return;
        removeFromCell(i);
        insertIntoCell(i, c);
    }
    // Calls visit(j) for every disk j in the (2 reach + 1)^2 cells around
    // cell c, in a fixed order; stops early when visit returns false.
    template <class Visit>
    void forEachNear(int c, int reach, Visit&& visit) const {
        const int cx = c % nx_, cy = c / nx_;
        const int x0 = std::max(cx - reach, 0), x1 = std::min(cx + reach, nx_ - 1);
        const int y0 = std::max(cy - reach, 0), y1 = std::min(cy + reach, ny_ - 1);
        for (int y = y0; y <= y1; ++y) {
            const int* row = head_.data() + static_cast<std::ptrdiff_t>(y) * nx_;
            for (int x = x0; x <= x1; ++x)
                for (int j = row[x]; j >= 0; j = disks_[j].next)
                    if (!visit(j)) return;
        }
    }

    // ---- prediction -------------------------------------------------------
    // Schedules the first event of disk i after now: the earliest of its cell
    // crossing, its wall contacts and its contacts with the disks of the 3 x 3
    // cells around it. The crossing bounds the horizon of the search.
    void predict(int i) {
        Disk& a = disks_[i];
        if (a.stopped) {
            a.kind = EventKind::None;
            tree_.set(i, kNever);
            return;
        }
        const Vec2 r = positionNow(a), v = velocityNow(a);
        const int cx = a.cell % nx_, cy = a.cell / nx_;
        double best = kNever;
        EventKind kind = EventKind::None;
        auto consider = [&](double tau, EventKind k) {
            if (tau < best) { best = tau; kind = k; }
        };
        // cell edges (none at the outer edges of the grid)
        if (v.x < 0 && cx > 0) consider(std::max(0.0, (cx * cellSize_ - r.x) / v.x), EventKind::CrossLeft);
        if (v.x > 0 && cx < nx_ - 1) consider(std::max(0.0, ((cx + 1) * cellSize_ - r.x) / v.x), EventKind::CrossRight);
        if (cy > 0) consider(fallTime(r.y - cy * cellSize_, v.y), EventKind::CrossDown);
        if (cy < ny_ - 1) consider(riseTime((cy + 1) * cellSize_ - r.y, v.y), EventKind::CrossUp);
        // walls
        const double half = 0.5 * d_;
        consider(floorContactTime(r.y - half, v.y), EventKind::Floor);
        consider(wallContactTime(r.x - half, -v.x), EventKind::LeftWall);
        consider(wallContactTime(width_ - half - r.x, v.x), EventKind::RightWall);
        // disks: moving ones first (a cheap quadratic each), which shrinks
        // the horizon; then the stopped ones (a quartic each, most of them
        // rejected by distance within that horizon), the last partner first:
        // a disk hopping on a support finds its next contact there.
        int partner = 0;
        std::uint32_t partnerCount = 0;
        auto take = [&](double tau, int j) {
            if (tau < best) {
                best = tau;
                kind = EventKind::Disk;
                partner = j;
                partnerCount = disks_[j].count;
            }
        };
        int stopped[kMaxNeighbours];
        int nStopped = 0;
        const int last = a.lastPartner;
        forEachNear(a.cell, 1, [&](int j) {
            const Disk& b = disks_[j];
            if (j == i) return true;
            if (!b.stopped) {
                take(pairContactTime(r - positionNow(b), v - velocityNow(b), d_), j);
            } else if (nStopped < kMaxNeighbours) {
                stopped[nStopped++] = j;
                if (j == last) std::swap(stopped[0], stopped[nStopped - 1]);
            } else {
                take(obstacleContactTime(r - b.r, v, d_, best), j);
            }
            return true;
        });
        const double speed = norm(v);
        for (int k = 0; k < nStopped; ++k) {
            const int j = stopped[k];
            // within `best` the disk gets no nearer than |dr| - (|v| best + best^2/2)
            const double reach = d_ + speed * best + 0.5 * best * best;
            const Vec2 dr = r - disks_[j].r;
            if (norm2(dr) <= reach * reach) take(obstacleContactTime(dr, v, d_, best), j);
        }
        a.kind = kind;
        a.partner = partner;
        a.partnerCount = partnerCount;
        tree_.set(i, now_ + best);
    }

    // ---- events -----------------------------------------------------------
    void execute(int i) {
        Disk& a = disks_[i];
        switch (a.kind) {
            case EventKind::Disk: {
                const int j = a.partner;
                if (disks_[j].count != a.partnerCount) {  // the partner changed course
                    ++stats_.stalePredictions;
                    predict(i);
                    return;
                }
                if (disks_[j].stopped) collideWithStopped(i, j); else collidePair(i, j);
                return;
            }
            case EventKind::Floor: collideWithWall(i, {0, 1}, kFloorId); return;
            case EventKind::LeftWall: collideWithWall(i, {1, 0}, kLeftWallId); return;
            case EventKind::RightWall: collideWithWall(i, {-1, 0}, kRightWallId); return;
            case EventKind::CrossLeft: crossCell(i, -1); return;
            case EventKind::CrossRight: crossCell(i, +1); return;
            case EventKind::CrossDown: crossCell(i, -nx_); return;
            case EventKind::CrossUp: crossCell(i, +nx_); return;
            case EventKind::None: break;
        }
        throw std::logic_error("settle: a disk without an event came up");
    }

    void crossCell(int i, int step) {
        ++stats_.cellCrossings;
        moveToCell(i, disks_[i].cell + step);
        predict(i);
    }

    void noteOverlap(double overlap) { stats_.maxOverlap = std::max(stats_.maxOverlap, overlap); }

    void collidePair(int i, int j) {
        Disk& a = disks_[i];
        Disk& b = disks_[j];
        advance(a);
        advance(b);
        const Vec2 dr = a.r - b.r;
        const double dist = norm(dr);
        noteOverlap(d_ - dist);
        const Vec2 n = (1.0 / dist) * dr;
        const Kick k = collideDisks(grains_, d_, n, a.v, b.v, a.w, b.w);
        a.v += k.dv1; a.w += k.dw1; ++a.count;
        b.v += k.dv2; b.w += k.dw2; ++b.count;
        ++stats_.diskCollisions;
        afterCollision(i, j, false, n);
        afterCollision(j, i, false, -n);
        predict(i);
        predict(j);
    }

    void collideWithStopped(int i, int j) {
        Disk& a = disks_[i];
        advance(a);
        const Vec2 dr = a.r - disks_[j].r;
        const double dist = norm(dr);
        noteOverlap(d_ - dist);
        const Vec2 n = (1.0 / dist) * dr;
        const Kick k = collideWithImmovable(grains_, d_, n, a.v, a.w);
        a.v += k.dv1; a.w += k.dw1; ++a.count;
        ++stats_.obstacleCollisions;
        afterCollision(i, j, true, n);
        predict(i);
    }

    void collideWithWall(int i, Vec2 n, int wallId) {
        Disk& a = disks_[i];
        advance(a);
        const double gap = wallId == kFloorId ? a.r.y : wallId == kLeftWallId ? a.r.x : width_ - a.r.x;
        noteOverlap(0.5 * d_ - gap);
        const Kick k = collideWithImmovable(grains_, d_, n, a.v, a.w);
        a.v += k.dv1; a.w += k.dw1; ++a.count;
        ++stats_.wallCollisions;
        afterCollision(i, wallId, true, n);
        predict(i);
    }

    // ---- stopping rules ---------------------------------------------------
    // Called for each moving participant just after its collision with the
    // body `partner` (disk index or wall code); n points from that body into
    // disk i. The book decides (engine/StoppingRules.h); this carries it out.
    void afterCollision(int i, int partner, bool partnerImmovable, Vec2 n) {
        Disk& a = disks_[i];
        a.lastPartner = partner;
        const double eTrans = 0.5 * norm2(a.v), eRot = 0.5 * inertia_ * a.w * a.w;
        switch (book_.afterCollision(i, now_, partner, partnerImmovable, eTrans, eRot)) {
            case StopAction::Continue: return;
            case StopAction::StopByEnergy: ++stats_.stoppedByEnergy; stop(i); return;
            case StopAction::StopOutright: ++stats_.stoppedOutright; stop(i); return;
            case StopAction::NetStopOutright: ++stats_.netStopped; stop(i); return;
            case StopAction::Detach:
                if (detach(i, partner, n)) {
                    ++stats_.detachments;
                    touched_[i] |= kDetached;
                    return;
                }
                [[fallthrough]];  // no room to move: slow it down instead
            case StopAction::SlowDown:
                ++stats_.zenoSlowdowns;
                touched_[i] |= kSlowed;
                slowDown(a);
                return;
            case StopAction::NetSlowDown:
                ++stats_.netSlowdowns;
                touched_[i] |= kNetSlowed;
                slowDown(a);
                return;
        }
    }

    static void slowDown(Disk& a) {
        a.v *= 1.0 / 3.0;
        a.w *= 1.0 / 3.0;
        ++a.count;
    }

    // A stopped disk schedules nothing, so the moving disks around it, whose
    // predictions assumed it flies on, must look again: it is now an obstacle.
    void stop(int i) {
        Disk& a = disks_[i];
        a.v = {};
        a.w = 0;
        a.stopped = true;
        ++a.count;
        book_.stopped(i);
        forEachNear(a.cell, 1, [&](int j) {
            if (j != i && !disks_[j].stopped) predict(j);
            return true;
        });
    }

    // Moves disk i away from the immovable body along n by the largest s in
    // detachMove * d * {1, 1/2, 1/4, ...} (down to 1e-3 of it) such that its
    // gap to every other disk and wall is at least s (its gap to the body);
    // s is also limited so that the potential energy gained does not exceed
    // the translational kinetic energy, which pays for it. Returns false when
    // no such move exists.
    bool detach(int i, int partner, Vec2 n) {
        Disk& a = disks_[i];
        const double eTrans = 0.5 * norm2(a.v);
        double s = rules_.detachMove * d_;
        if (n.y > 0) s = std::min(s, eTrans / n.y);
        const double sMin = 1e-3 * rules_.detachMove * d_;
        const double half = 0.5 * d_;
        for (; s >= sMin; s *= 0.5) {
            const Vec2 r = a.r + s * n;
            bool free = true;
            if (partner != kFloorId && r.y - half < s) free = false;
            if (partner != kLeftWallId && r.x - half < s) free = false;
            if (partner != kRightWallId && width_ - half - r.x < s) free = false;
            if (free) {
                forEachNear(cellOf(r), 2, [&](int j) {
                    if (j != i && j != partner && norm(r - positionNow(disks_[j])) - d_ < s) free = false;
                    return free;
                });
            }
            if (!free) continue;
            if (n.y > 0 && eTrans > 0) a.v *= std::sqrt(std::max(0.0, 1.0 - s * n.y / eTrans));
            a.r = r;
            ++a.count;
            moveToCell(i, cellOf(r));
            return true;
        }
        return false;
    }

    // ---- end and checks ---------------------------------------------------
    SettleStats finish() {
        stats_.atRest = true;
        stats_.stillMoving = 0;
        for (int i = 0; i < n_; ++i) {
            Disk& a = disks_[i];
            if (!a.stopped) {
                ++stats_.stillMoving;
                stats_.atRest = false;
                advance(a);
            }
            set_.position[i] = a.r;
            set_.velocity[i] = a.v;
            set_.spin[i] = a.w;
        }
        for (const auto bits : touched_) {
            stats_.detachedDisks += (bits & kDetached) ? 1 : 0;
            stats_.slowedDisks += (bits & kSlowed) ? 1 : 0;
            stats_.netSlowedDisks += (bits & kNetSlowed) ? 1 : 0;
        }
        stats_.zenoRunCosts = book_.costs();
        stats_.duration = now_;
        return stats_;
    }

    [[noreturn]] void fail(const std::string& what) const {
        std::ostringstream s;
        s.precision(17);
        s << "settle check failed after event " << stats_.events << " at t = " << now_ << ": " << what;
        throw std::logic_error(s.str());
    }

    // Brute force over all pairs: no overlap beyond 1e-9 d, and no contact
    // earlier than the calendar's next event.
    void checkState() const {
        const double tol = 1e-9 * d_;
        const double next = tree_.firstTime();
        const double horizon = next - now_;
        for (int i = 0; i < n_; ++i) {
            const Disk& a = disks_[i];
            const Vec2 r = positionNow(a), v = velocityNow(a);
            if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(v.x) ||
                !std::isfinite(v.y) || !std::isfinite(a.w))
                fail("disk " + std::to_string(i) + " is not finite");
            if (r.y < 0.5 * d_ - tol || r.x < 0.5 * d_ - tol || r.x > width_ - 0.5 * d_ + tol)
                fail("disk " + std::to_string(i) + " is outside the container");
            const int cx = a.cell % nx_, cy = a.cell / nx_;
            if ((cx > 0 && r.x < cx * cellSize_ - tol) || (cx < nx_ - 1 && r.x > (cx + 1) * cellSize_ + tol) ||
                (cy > 0 && r.y < cy * cellSize_ - tol) || (cy < ny_ - 1 && r.y > (cy + 1) * cellSize_ + tol))
                fail("disk " + std::to_string(i) + " is outside its cell");
            for (int j = i + 1; j < n_; ++j) {
                const Disk& b = disks_[j];
                const Vec2 rb = positionNow(b);
                if (d_ - norm(r - rb) > tol)
                    fail("disks " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " +
                         std::to_string((d_ - norm(r - rb)) / d_) + " d");
                if (a.stopped && b.stopped) continue;
                // A contact before the next event is a missed collision if
                // the disks would then overlap by more than the tolerance
                // (grazing contacts are ill-conditioned in time, not in space).
                const Vec2 vb = velocityNow(b);
                double tau;
                if (!a.stopped && !b.stopped) tau = pairContactTime(r - rb, v - vb, d_);
                else if (b.stopped) tau = obstacleContactTime(r - rb, v, d_, horizon);
                else tau = obstacleContactTime(rb - r, vb, d_, horizon);
                if (!(tau < horizon)) continue;
                auto gravity = [](const Disk& c, double s) { return c.stopped ? 0.0 : 0.5 * s * s; };
                double worst = 0;
                for (int k = 0; k <= 16; ++k) {
                    const double s = tau + (horizon - tau) * k / 16.0;
                    const Vec2 pa = r + s * v - Vec2{0, gravity(a, s)};
                    const Vec2 pb = rb + s * vb - Vec2{0, gravity(b, s)};
                    worst = std::max(worst, d_ - norm(pa - pb));
                }
                if (worst > tol) {
                    std::ostringstream m;
                    m.precision(17);
                    m << "disks " << i << " and " << j << " touch at +" << tau << " before the next event at +"
                      << horizon << " and overlap by " << worst / d_ << " d (missed collision); stopped "
                      << a.stopped << b.stopped << ", events " << static_cast<int>(a.kind) << " "
                      << static_cast<int>(b.kind) << ", partners " << a.partner << " " << b.partner;
                    fail(m.str());
                }
            }
        }
    }

    DiskSet& set_;
    const double d_, width_;
    const Grains grains_;
    const StoppingRules rules_;
    const bool check_;
    const int n_;
    double inertia_ = 0;
    int nx_ = 1, ny_ = 1;
    double cellSize_ = 1;
    std::vector<int> head_;
    std::vector<Disk> disks_;
    // Which stopping paths touched each disk in this settling (kDetached ...).
    std::vector<std::uint8_t> touched_;
    StoppingBook book_;
    EventTree tree_;
    double now_ = 0;
    SettleStats stats_;
};

}  // namespace

SettleStats settleUntilAtRest(DiskSet& disks, double d, const Container& box, const Grains& grains,
                              const StoppingRules& rules, bool checkEveryEvent) {
    if (disks.size() == 0) {
        SettleStats s;
        s.atRest = true;
        return s;
    }
    return Settler(disks, d, box, grains, rules, checkEveryEvent).run();
}

}  // namespace tapsim
