#include "Settler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "EventTree.h"

namespace tapsim {
namespace {

// The kinds of event. Each moving disk has exactly one scheduled: the
// earliest of its kinds below (the structs of that name predict and carry
// them out).
enum class EventKind : std::uint8_t { None, ShellExit, WallContact, PairContact, ObstacleContact };

// Partner codes of the walls (for the stopping rules): -1 - wall index.
constexpr int wallCode(int w) { return -1 - w; }

// A disk's flight at its own local time t (Lubachevsky): position r,
// velocity v and spin w at t; between events it flies a parabola.
struct Flight {
    Vec2 r, v;
    double t = 0, w = 0;
};

// The rest of a disk's state.
struct DiskState {
    std::uint32_t count = 0;  // bumped at every change of velocity: invalidates predictions
    bool stopped = false;
    EventKind kind = EventKind::None;  // the scheduled event (its time lives in the EventTree)
    int partner = 0;                   // its disk or wall
    std::uint32_t partnerCount = 0;    // that disk's count when it was predicted
    int lastPartner = 0;               // the body of its last collision (disk index or wall code)
    std::uint8_t touched = 0;          // stopping paths that acted on it (kDetached ...)
};
constexpr std::uint8_t kDetached = 1, kSlowed = 2, kNetSlowed = 4;

// The neighbourhoods (Donev, Torquato and Stillinger's neighbour lists for
// event-driven dynamics, with square neighbourhoods): each disk i has a
// square of half side half_i around ref_i that it does not leave without a
// ShellExit event (stopped disks: half 0 at their position). Two disks can
// touch while both are in their squares only if the squares, grown by the
// radii, overlap: then each is on the other's list. A list holds the moving
// neighbours first, then the stopped ones. A grid of cells over the squares'
// centres finds the new neighbours when a list is rebuilt. Between periodic
// sides the squares' centres stay in [0, width), distances across the seam
// are taken to the nearest image, and the cells wrap round in x.
class Neighbourhoods {
public:
    // The disks from `firstFixed` on are stopped from the start (a rough floor's).
    Neighbourhoods(const std::vector<Flight>& flights, const std::vector<Body>& bodies, const Geometry& box,
                   const std::vector<PlaneWall>& walls, int firstFixed, double shell)
        : n_(static_cast<int>(flights.size())), box_(box), walls_(walls), ref_(n_), half_(n_), cell_(n_), next_(n_),
          prev_(n_), moving_(n_, 0), stopped_(n_, 0), nearWalls_(n_, 0) {
        const double width = box.width;
        double rMax = 0, rMin = kNever, top = 0;
        for (const Body& b : bodies) rMax = std::max(rMax, b.radius), rMin = std::min(rMin, b.radius);
        for (const Flight& f : flights) top = std::max(top, f.r.y);
        const double dMax = 2.0 * rMax;
        tol_ = 1e-9 * dMax;
        moveHalf_ = 0.5 * shell * dMax;
        // Per axis, listed squares lie closer than 2 rMax + 2 half: cells of
        // at least that side find them in the 3 x 3 cells around.
        const double side = dMax + 2.0 * moveHalf_ + 2.0 * tol_;
        nx_ = std::max(1, static_cast<int>(std::floor(width / side)));
        cellSize_ = width / nx_;
        ny_ = static_cast<int>(std::floor(top / cellSize_)) + 2;
        head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
        // Capacity: the neighbours' centres lie, now, in a square of side
        // 2 (side + half) around ref_i; disks of radius >= rMin that do not
        // overlap fill at most its area grown by rMin, pi rMin^2 each.
        const double span = 2.0 * (side + moveHalf_) + 2.0 * rMin;
        capacity_ = static_cast<int>(span * span / (M_PI * rMin * rMin)) + 2;
        list_.assign(static_cast<std::size_t>(n_) * capacity_, -1);
        for (int i = 0; i < n_; ++i) {
            ref_[i] = flights[i].r;
            half_[i] = i < firstFixed ? moveHalf_ : 0.0;
            insert(i, cellOf(ref_[i]));
            noteWalls(i, bodies[i].radius);
        }
        for (int i = 0; i < n_; ++i)
            forEachInCells(cell_[i], 1, [&](int j) {
                if (j <= i || !mayTouch(i, j, bodies) || i >= firstFixed) return true;
                if (j >= firstFixed) addStopped(i, j); else addMoving(i, j);
                addMoving(j, i);
                return true;
            });
    }

    const int* moving(int i) const { return &list_[static_cast<std::size_t>(i) * capacity_]; }
    int movingCount(int i) const { return moving_[i]; }
    const int* stopped(int i) const { return moving(i) + moving_[i]; }
    int stoppedCount(int i) const { return stopped_[i]; }
    Vec2 lower(int i) const { return ref_[i] - Vec2{half_[i], half_[i]}; }
    Vec2 upper(int i) const { return ref_[i] + Vec2{half_[i], half_[i]}; }
    // Bit w set: disk i can touch wall w without leaving its square.
    unsigned nearWalls(int i) const { return nearWalls_[i]; }

    // Can disks i and j touch while both stay in their squares?
    bool mayTouch(int i, int j, const std::vector<Body>& bodies) const {
        const double h = half_[i] + half_[j], sigma = bodies[i].radius + bodies[j].radius + tol_;
        const double dx = std::max(std::fabs(box_.separation(ref_[i], ref_[j]).x) - h, 0.0);
        const double dy = std::max(std::fabs(ref_[i].y - ref_[j].y) - h, 0.0);
        return dx * dx + dy * dy < sigma * sigma;
    }

    // Moving disk i, now at r, takes a new square around r and a new list.
    void rebuild(int i, Vec2 r, const std::vector<Body>& bodies, const std::vector<DiskState>& state) {
        const int* old = moving(i);
        for (int k = 0; k < moving_[i] + stopped_[i]; ++k) removeMoving(old[k], i);
        moving_[i] = stopped_[i] = 0;
        ref_[i] = r;
        relocate(i);
        noteWalls(i, bodies[i].radius);
        forEachInCells(cell_[i], 1, [&](int j) {
            if (j != i && mayTouch(i, j, bodies)) {
                if (state[j].stopped) addStopped(i, j); else addMoving(i, j);
                addMoving(j, i);
            }
            return true;
        });
    }

    // Disk i, at r, was stopped: its square shrinks to its position, and it
    // moves to the stopped part of its neighbours' lists.
    void stop(int i, Vec2 r) {
        const int* list = moving(i);
        for (int k = 0; k < moving_[i] + stopped_[i]; ++k) toStopped(list[k], i);
        ref_[i] = r;
        half_[i] = 0.0;
        relocate(i);
    }

    // Calls visit(j) for every disk j whose square's centre is in the
    // (2 reach + 1)^2 cells around the one of point p; stops early when
    // visit returns false.
    template <class Visit>
    void forEachNear(Vec2 p, int reach, Visit&& visit) const { forEachInCells(cellOf(p), reach, visit); }

    // For the checks: is j on i's list, in the part its state says?
    bool lists(int i, int j, bool stoppedPart) const {
        const int* a = stoppedPart ? stopped(i) : moving(i);
        return std::find(a, a + (stoppedPart ? stopped_[i] : moving_[i]), j) != a + (stoppedPart ? stopped_[i] : moving_[i]);
    }

private:
    void noteWalls(int i, double radius) {
        unsigned bits = 0;
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            const Vec2 n = walls_[w].n;
            const Vec2 nearest{ref_[i].x - std::copysign(half_[i], n.x), ref_[i].y - std::copysign(half_[i], n.y)};
            if (walls_[w].gap(nearest, radius) <= tol_) bits |= 1u << w;
        }
        nearWalls_[i] = static_cast<std::uint8_t>(bits);
    }
    int* slot(int i) { return &list_[static_cast<std::size_t>(i) * capacity_]; }
    void checkRoom(int i) const {
        if (moving_[i] + stopped_[i] >= capacity_)
            throw std::logic_error("settle: the neighbour list of disk " + std::to_string(i) + " holds more than " +
                                   std::to_string(capacity_) + " disks: they overlap");
    }
    void addMoving(int i, int j) {
        checkRoom(i);
        int* a = slot(i);
        a[moving_[i] + stopped_[i]] = a[moving_[i]];
        a[moving_[i]++] = j;
    }
    void addStopped(int i, int j) {
        checkRoom(i);
        slot(i)[moving_[i] + stopped_[i]++] = j;
    }
    void removeMoving(int i, int j) {
        int* a = slot(i);
        const int p = static_cast<int>(std::find(a, a + moving_[i], j) - a);
        a[p] = a[moving_[i] - 1];
        a[moving_[i] - 1] = a[moving_[i] + stopped_[i] - 1];
        --moving_[i];
    }
    void toStopped(int i, int j) {
        int* a = slot(i);
        const int p = static_cast<int>(std::find(a, a + moving_[i], j) - a);
        std::swap(a[p], a[moving_[i] - 1]);
        --moving_[i];
        ++stopped_[i];
    }

    // Square cells; the top row reaches up without bound, so a disk can fly
    // as high as it likes.
    int cellOf(Vec2 r) const {
        const int cx = std::clamp(static_cast<int>(std::floor(r.x / cellSize_)), 0, nx_ - 1);
        const int cy = std::clamp(static_cast<int>(std::floor(r.y / cellSize_)), 0, ny_ - 1);
        return cy * nx_ + cx;
    }
    void insert(int i, int c) {
        cell_[i] = c;
        prev_[i] = -1;
        next_[i] = head_[c];
        if (next_[i] >= 0) prev_[next_[i]] = i;
        head_[c] = i;
    }
    void relocate(int i) {
        const int c = cellOf(ref_[i]);
        if (c == cell_[i]) return;
        if (prev_[i] >= 0) next_[prev_[i]] = next_[i]; else head_[cell_[i]] = next_[i];
        if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
        insert(i, c);
    }
    template <class Visit>
    void forEachInCells(int c, int reach, Visit&& visit) const {
        const int cx = c % nx_, cy = c / nx_;
        int x0 = std::max(cx - reach, 0), x1 = std::min(cx + reach, nx_ - 1);
        if (box_.periodic()) {  // every column at most once, however narrow the box
            x0 = cx - reach, x1 = cx + reach;
            if (x1 - x0 + 1 >= nx_) x0 = 0, x1 = nx_ - 1;
        }
        const int y0 = std::max(cy - reach, 0), y1 = std::min(cy + reach, ny_ - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const int column = x < 0 ? x + nx_ : x >= nx_ ? x - nx_ : x;
                for (int j = head_[static_cast<std::size_t>(y) * nx_ + column]; j >= 0; j = next_[j])
                    if (!visit(j)) return;
            }
    }

    int n_;
    const Geometry& box_;
    std::vector<PlaneWall> walls_;
    std::vector<Vec2> ref_;
    std::vector<double> half_;
    std::vector<int> cell_, next_, prev_, head_;
    std::vector<int> moving_, stopped_;  // list lengths
    std::vector<int> list_;              // capacity_ entries per disk
    std::vector<std::uint8_t> nearWalls_;
    int capacity_ = 0, nx_ = 1, ny_ = 1;
    double cellSize_ = 1, moveHalf_ = 0, tol_ = 0;
};

// The earliest event found so far in one prediction.
struct Candidate {
    double time;
    EventKind kind;
    int partner = 0;
};

class Settler;

// ---- the kinds of event ---------------------------------------------------
// Each predicts, for one moving disk at (r, v) now, whether it comes before
// the candidate (and then lowers it), and carries itself out when it comes up.

// The disk leaves its square: its list is rebuilt around where it is.
struct ShellExit {
    static void predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c);
    static void execute(Settler& s, int i);
};
// The disk touches one of the container's plane walls.
struct WallContact {
    static void predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c);
    static void execute(Settler& s, int i);
};
// The disk touches a moving disk of its list (a quadratic: both fall alike).
struct PairContact {
    static void predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c);
    static void execute(Settler& s, int i);
};
// The disk touches a stopped disk of its list (a quartic: only it falls).
// The disk of its last collision, if stopped, is tried first of all
// (predictLast), since a disk hopping on a support finds its next contact
// there, and the searches after it are cut short; the others come last
// (predict), after the cheap pair contacts have shortened the horizon too.
struct ObstacleContact {
    static void predictLast(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c);
    static void predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c);
    static void execute(Settler& s, int i);
    static void consider(const Settler& s, int i, int j, Vec2 r, Vec2 v, Candidate& c);
};

class Settler {
public:
    Settler(DiskSet& set, const Geometry& box, const Grains& grains, const StoppingRules& rules,
            const Numerics& numerics, Frames* frames)
        : frames_(frames), set_(set), box_(box), walls_(box.walls()), grains_(grains), rules_(rules), numerics_(numerics),
          moving_(set.size()), n_(moving_ + static_cast<int>(box.floorDisks.size())), flight_(init(set, box)),
          body_(bodies(set, box)), state_(n_), book_(n_, rules),
          lists_(flight_, body_, box, walls_, moving_, numerics.shell), tree_(std::max(n_, 1)) {
        if (walls_.size() > 8) throw std::logic_error("settle: more than 8 walls");
        for (int i = moving_; i < n_; ++i) state_[i].stopped = true;
    }

    SettleStats run() {
        for (int i = 0; i < n_; ++i) predict(i);
        while (true) {
            const int i = tree_.first();
            const double t = tree_.firstTime();
            if (t == kNever) break;
            if (stats_.events >= rules_.eventBudget) break;
            takeFramesUntil(t);
            ++stats_.events;
            now_ = t;
            switch (state_[i].kind) {
                case EventKind::ShellExit: ShellExit::execute(*this, i); break;
                case EventKind::WallContact: WallContact::execute(*this, i); break;
                case EventKind::PairContact: PairContact::execute(*this, i); break;
                case EventKind::ObstacleContact: ObstacleContact::execute(*this, i); break;
                case EventKind::None: throw std::logic_error("settle: a disk without an event came up");
            }
            if (numerics_.checkEveryEvent) checkState();
        }
        SettleStats s = finish();
        if (frames_) frames_->time.push_back(now_), frames_->positions.push_back(set_.position);
        return s;
    }

private:
    // The frames due before the event at time t (none after kMaxFrames).
    void takeFramesUntil(double t) {
        if (!frames_) return;
        for (;;) {
            const auto k = frames_->time.size();
            const double at = static_cast<double>(k) * frames_->every;
            if (at >= t || k + 1 >= static_cast<std::size_t>(kMaxFrames)) return;
            std::vector<Vec2> p(static_cast<std::size_t>(moving_));
            for (int i = 0; i < moving_; ++i) {
                const Flight& f = flight_[i];
                p[i] = state_[i].stopped ? f.r : dyn_.position(f.r, f.v, at - f.t);
                p[i].x = box_.wrap(p[i].x);
            }
            frames_->time.push_back(at);
            frames_->positions.push_back(std::move(p));
        }
    }

    friend struct ShellExit;
    friend struct WallContact;
    friend struct PairContact;
    friend struct ObstacleContact;

    // The disks of the set, then the floor's fixed disks (at rest, immovable).
    static std::vector<Flight> init(const DiskSet& set, const Geometry& box) {
        std::vector<Flight> f(set.size());
        for (int i = 0; i < set.size(); ++i) f[i] = {set.position[i], set.velocity[i], 0.0, set.spin[i]};
        for (Vec2 p : box.floorDisks) f.push_back({p, {}, 0.0, 0.0});
        return f;
    }
    static std::vector<Body> bodies(const DiskSet& set, const Geometry& box) {
        std::vector<Body> b = set.body;
        b.insert(b.end(), box.floorDisks.size(), Body::homogeneous(1.0, box.floorRadius));
        return b;
    }
    // Between periodic sides: disk i, moving, is re-anchored now and its x
    // brought back into [0, width) (it may have left it by up to its
    // square's half side). Its flight is only translated by the period.
    void wrapPeriodic(int i) {
        if (!box_.periodic()) return;
        advance(i);
        flight_[i].r.x = box_.wrap(flight_[i].r.x);
    }

    // ---- kinematics (stopped disks are immovable: v = 0, no gravity) ------
    Vec2 positionNow(int i) const {
        const Flight& f = flight_[i];
        return state_[i].stopped ? f.r : dyn_.position(f.r, f.v, now_ - f.t);
    }
    Vec2 velocityNow(int i) const {
        const Flight& f = flight_[i];
        return state_[i].stopped ? Vec2{} : dyn_.velocity(f.v, now_ - f.t);
    }
    void advance(int i) {
        if (state_[i].stopped) return;
        Flight& f = flight_[i];
        f.r = positionNow(i);
        f.v = velocityNow(i);
        f.t = now_;
    }

    // Schedules the first event of moving disk i after now.
    void predict(int i) {
        if (state_[i].stopped) {
            state_[i].kind = EventKind::None;
            tree_.set(i, kNever);
            return;
        }
        const Vec2 r = positionNow(i), v = velocityNow(i);
        Candidate c{kNever, EventKind::None};
        ShellExit::predict(*this, i, r, v, c);  // always finite: bounds the rest
        WallContact::predict(*this, i, r, v, c);
        ObstacleContact::predictLast(*this, i, r, v, c);
        PairContact::predict(*this, i, r, v, c);
        ObstacleContact::predict(*this, i, r, v, c);
        DiskState& a = state_[i];
        a.kind = c.kind;
        a.partner = c.partner;
        a.partnerCount = c.kind == EventKind::PairContact || c.kind == EventKind::ObstacleContact
                             ? state_[c.partner].count : 0;
        tree_.set(i, now_ + c.time);
    }

    // A disk event whose partner changed course since it was predicted.
    bool stale(int i) {
        if (state_[state_[i].partner].count == state_[i].partnerCount) return false;
        ++stats_.stalePredictions;
        predict(i);
        return true;
    }

    void changeVelocity(int i, const Kick& k, bool first) {
        Flight& f = flight_[i];
        f.v += first ? k.dv1 : k.dv2;
        f.w += first ? k.dw1 : k.dw2;
        ++state_[i].count;
    }

    void noteOverlap(double overlap) { stats_.maxOverlap = std::max(stats_.maxOverlap, overlap); }

    // ---- stopping rules ---------------------------------------------------
    // Called for each moving participant just after its collision with the
    // body `partner` (disk index or wall code); n points from that body into
    // disk i. The book decides (engine/StoppingRules.h); this carries it out.
    void afterCollision(int i, int partner, bool partnerImmovable, Vec2 n) {
        DiskState& a = state_[i];
        Flight& f = flight_[i];
        a.lastPartner = partner;
        const Body& b = body_[i];
        // per unit mass: the rule asks how fast a disk still moves, whatever its size
        const double eTrans = 0.5 * norm2(f.v), eRot = 0.5 * b.inertia * f.w * f.w / b.mass;
        switch (book_.afterCollision(i, now_, partner, partnerImmovable, eTrans, eRot)) {
            case StopAction::Continue: return;
            case StopAction::StopByEnergy: ++stats_.stoppedByEnergy; stop(i); return;
            case StopAction::StopOutright: ++stats_.stoppedOutright; stop(i); return;
            case StopAction::NetStopOutright: ++stats_.netStopped; stop(i); return;
            case StopAction::Detach:
                if (detach(i, partner, n)) {
                    ++stats_.detachments;
                    a.touched |= kDetached;
                    return;
                }
                [[fallthrough]];  // no room to move: slow it down instead
            case StopAction::SlowDown:
                ++stats_.zenoSlowdowns;
                a.touched |= kSlowed;
                slowDown(i);
                return;
            case StopAction::NetSlowDown:
                ++stats_.netSlowdowns;
                a.touched |= kNetSlowed;
                slowDown(i);
                return;
        }
    }

    void slowDown(int i) {
        flight_[i].v *= 1.0 / 3.0;
        flight_[i].w *= 1.0 / 3.0;
        ++state_[i].count;
    }

    // A stopped disk schedules nothing, so its moving neighbours, whose
    // predictions assumed it flies on, must look again: it is now an obstacle.
    void stop(int i) {
        Flight& f = flight_[i];
        f.r.x = box_.wrap(f.r.x);
        f.v = {};
        f.w = 0;
        state_[i].stopped = true;
        ++state_[i].count;
        book_.stopped(i);
        lists_.stop(i, f.r);
        const int* moving = lists_.moving(i);
        for (int k = 0; k < lists_.movingCount(i); ++k) predict(moving[k]);
    }

    // Moves disk i away from the immovable body along n by the largest s in
    // detachMove * d * {1, 1/2, 1/4, ...} (down to 1e-3 of it) such that its
    // gap to every other disk and wall is at least s (its gap to the body);
    // s is also limited so that the potential energy gained does not exceed
    // the translational kinetic energy, which pays for it. Returns false when
    // no such move exists. A disk that moved takes a new list.
    bool detach(int i, int partner, Vec2 n) {
        Flight& f = flight_[i];
        const Body& b = body_[i];
        const double eTrans = 0.5 * b.mass * norm2(f.v);
        double s = rules_.detachMove * 2.0 * b.radius;
        if (n.y > 0) s = std::min(s, eTrans / dyn_.potential(b.mass, n.y));
        const double sMin = 1e-3 * rules_.detachMove * 2.0 * b.radius;
        for (; s >= sMin; s *= 0.5) {
            const Vec2 r = f.r + s * n;
            bool free = true;
            for (int w = 0; w < static_cast<int>(walls_.size()) && free; ++w)
                if (wallCode(w) != partner && walls_[w].gap(r, b.radius) < s) free = false;
            if (free) {
                lists_.forEachNear(r, 2, [&](int j) {
                    if (j != i && j != partner && norm(box_.separation(r, positionNow(j))) - b.radius - body_[j].radius < s)
                        free = false;
                    return free;
                });
            }
            if (!free) continue;
            if (n.y > 0 && eTrans > 0) f.v *= std::sqrt(std::max(0.0, 1.0 - dyn_.potential(b.mass, s * n.y) / eTrans));
            f.r = {box_.wrap(r.x), r.y};
            ++state_[i].count;
            lists_.rebuild(i, f.r, body_, state_);
            return true;
        }
        return false;
    }

    // ---- end and checks ---------------------------------------------------
    SettleStats finish() {
        stats_.atRest = true;
        stats_.stillMoving = 0;
        for (int i = 0; i < moving_; ++i) {
            if (!state_[i].stopped) {
                ++stats_.stillMoving;
                stats_.atRest = false;
                advance(i);
                flight_[i].r.x = box_.wrap(flight_[i].r.x);
            }
            set_.position[i] = flight_[i].r;
            set_.velocity[i] = flight_[i].v;
            set_.spin[i] = flight_[i].w;
            stats_.detachedDisks += (state_[i].touched & kDetached) ? 1 : 0;
            stats_.slowedDisks += (state_[i].touched & kSlowed) ? 1 : 0;
            stats_.netSlowedDisks += (state_[i].touched & kNetSlowed) ? 1 : 0;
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

    // Brute force over all pairs: no overlap beyond 1e-9 d, no contact
    // earlier than the calendar's next event, every moving disk inside its
    // square, every pair that could touch on each other's lists.
    void checkState() const {
        const double next = tree_.firstTime();
        const double horizon = next - now_;
        for (int i = 0; i < n_; ++i) {
            const DiskState& a = state_[i];
            const Vec2 r = positionNow(i), v = velocityNow(i);
            const double tol = 1e-9 * 2.0 * body_[i].radius;
            if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(v.x) || !std::isfinite(v.y) ||
                !std::isfinite(flight_[i].w))
                fail("disk " + std::to_string(i) + " is not finite");
            for (const PlaneWall& w : walls_)
                if (w.gap(r, body_[i].radius) < -tol) fail("disk " + std::to_string(i) + " is outside the container");
            const Vec2 lo = lists_.lower(i), hi = lists_.upper(i);
            if (r.x < lo.x - tol || r.y < lo.y - tol || r.x > hi.x + tol || r.y > hi.y + tol)
                fail("disk " + std::to_string(i) + " is outside its neighbourhood");
            for (int j = i + 1; j < n_; ++j) {
                const DiskState& b = state_[j];
                const Vec2 rb = positionNow(j), dr = box_.separation(r, rb);
                const double sigma = body_[i].radius + body_[j].radius;
                if (sigma - norm(dr) > tol)
                    fail("disks " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " +
                         std::to_string((sigma - norm(dr)) / sigma) + " d");
                if (a.stopped && b.stopped) continue;
                if (lists_.mayTouch(i, j, body_) && !(lists_.lists(i, j, b.stopped) && lists_.lists(j, i, a.stopped)))
                    fail("disks " + std::to_string(i) + " and " + std::to_string(j) +
                         " could touch but are not on each other's lists");
                // A contact before the next event is a missed collision if
                // the disks would then overlap by more than the tolerance
                // (grazing contacts are ill-conditioned in time, not in space).
                const Vec2 vb = velocityNow(j);
                double tau;
                if (!a.stopped && !b.stopped) tau = Dynamics::pairContact(dr, v - vb, sigma);
                else if (b.stopped) tau = dyn_.obstacleContact(dr, v, sigma, horizon);
                else tau = dyn_.obstacleContact(-dr, vb, sigma, horizon);
                if (!(tau < horizon)) continue;
                double worst = 0;
                for (int k = 0; k <= 16; ++k) {
                    const double s = tau + (horizon - tau) * k / 16.0;
                    const Vec2 pa = a.stopped ? r : dyn_.position(r, v, s);
                    const Vec2 pb = b.stopped ? rb : dyn_.position(rb, vb, s);
                    worst = std::max(worst, sigma - norm(box_.separation(pa, pb)));
                }
                if (worst > tol) {
                    std::ostringstream m;
                    m.precision(17);
                    m << "disks " << i << " and " << j << " touch at +" << tau << " before the next event at +"
                      << horizon << " and overlap by " << worst / sigma << " d (missed collision); stopped "
                      << a.stopped << b.stopped << ", events " << static_cast<int>(a.kind) << " "
                      << static_cast<int>(b.kind) << ", partners " << a.partner << " " << b.partner;
                    fail(m.str());
                }
            }
        }
    }

    Frames* frames_;
    DiskSet& set_;
    const Geometry& box_;
    const std::vector<PlaneWall> walls_;
    const Grains grains_;
    const StoppingRules rules_;
    const Numerics numerics_;
    const Dynamics dyn_{};
    const int moving_;  // the disks of the set; from moving_ on, the floor's fixed disks
    const int n_;
    std::vector<Flight> flight_;
    const std::vector<Body> body_;
    std::vector<DiskState> state_;
    StoppingBook book_;
    Neighbourhoods lists_;
    EventTree tree_;
    double now_ = 0;
    SettleStats stats_;
};

// ---- ShellExit -------------------------------------------------------------
void ShellExit::predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c) {
    const double t = s.dyn_.boxExit(r, v, s.lists_.lower(i), s.lists_.upper(i));
    if (t < c.time) c = {t, EventKind::ShellExit};
}
void ShellExit::execute(Settler& s, int i) {
    ++s.stats_.shellExits;
    s.wrapPeriodic(i);
    s.lists_.rebuild(i, s.positionNow(i), s.body_, s.state_);
    s.predict(i);
}

// ---- WallContact -----------------------------------------------------------
void WallContact::predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c) {
    const double radius = s.body_[i].radius;
    for (unsigned near = s.lists_.nearWalls(i), w = 0; near; near >>= 1, ++w) {
        if (!(near & 1u)) continue;  // out of reach without leaving its square
        const double t = s.dyn_.wallContact(s.walls_[w], r, v, radius);
        if (t < c.time) c = {t, EventKind::WallContact, static_cast<int>(w)};
    }
}
void WallContact::execute(Settler& s, int i) {
    const PlaneWall& w = s.walls_[s.state_[i].partner];
    s.advance(i);
    Flight& f = s.flight_[i];
    s.noteOverlap(-w.gap(f.r, s.body_[i].radius));
    s.changeVelocity(i, collideWithImmovable(s.grains_, w.n, f.v, f.w, s.body_[i]), true);
    ++s.stats_.wallCollisions;
    s.afterCollision(i, wallCode(s.state_[i].partner), true, w.n);
    s.predict(i);
}

// ---- PairContact -----------------------------------------------------------
void PairContact::predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c) {
    const int* list = s.lists_.moving(i);
    const double radius = s.body_[i].radius;
    for (int k = 0; k < s.lists_.movingCount(i); ++k) {
        const int j = list[k];
        const Flight& f = s.flight_[j];  // moving, as every disk of this part of the list
        const double dt = s.now_ - f.t;
        const double t = Dynamics::pairContact(s.box_.separation(r, s.dyn_.position(f.r, f.v, dt)),
                                               v - s.dyn_.velocity(f.v, dt), radius + s.body_[j].radius);
        if (t < c.time) c = {t, EventKind::PairContact, j};
    }
}
void PairContact::execute(Settler& s, int i) {
    if (s.stale(i)) return;
    const int j = s.state_[i].partner;
    s.advance(i);
    s.advance(j);
    Flight& a = s.flight_[i];
    Flight& b = s.flight_[j];
    const Vec2 dr = s.box_.separation(a.r, b.r);
    const double dist = norm(dr);
    s.noteOverlap(s.body_[i].radius + s.body_[j].radius - dist);
    const Vec2 n = (1.0 / dist) * dr;
    const Kick k = collideDisks(s.grains_, n, a.v, a.w, s.body_[i], b.v, b.w, s.body_[j]);
    s.changeVelocity(i, k, true);
    s.changeVelocity(j, k, false);
    ++s.stats_.diskCollisions;
    s.afterCollision(i, j, false, n);
    s.afterCollision(j, i, false, -n);
    s.predict(i);
    s.predict(j);
}

// ---- ObstacleContact -------------------------------------------------------
void ObstacleContact::predictLast(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c) {
    const int last = s.state_[i].lastPartner;
    if (last >= 0 && s.state_[last].stopped) consider(s, i, last, r, v, c);
}
void ObstacleContact::predict(const Settler& s, int i, Vec2 r, Vec2 v, Candidate& c) {
    const int last = s.state_[i].lastPartner;
    const int* list = s.lists_.stopped(i);
    for (int k = 0; k < s.lists_.stoppedCount(i); ++k)
        if (list[k] != last) consider(s, i, list[k], r, v, c);
}
void ObstacleContact::consider(const Settler& s, int i, int j, Vec2 r, Vec2 v, Candidate& c) {
    const double t = s.dyn_.obstacleContact(s.box_.separation(r, s.flight_[j].r), v,
                                            s.body_[i].radius + s.body_[j].radius, c.time);
    if (t < c.time) c = {t, EventKind::ObstacleContact, j};
}
void ObstacleContact::execute(Settler& s, int i) {
    if (s.stale(i)) return;
    const int j = s.state_[i].partner;
    s.advance(i);
    Flight& a = s.flight_[i];
    const Vec2 dr = s.box_.separation(a.r, s.flight_[j].r);
    const double dist = norm(dr);
    s.noteOverlap(s.body_[i].radius + s.body_[j].radius - dist);
    const Vec2 n = (1.0 / dist) * dr;
    s.changeVelocity(i, collideWithImmovable(s.grains_, n, a.v, a.w, s.body_[i]), true);
    ++s.stats_.obstacleCollisions;
    s.afterCollision(i, j, true, n);
    s.predict(i);
}

}  // namespace

SettleStats settleUntilAtRest(DiskSet& disks, const Geometry& box, const Grains& grains,
                              const StoppingRules& rules, const Numerics& numerics, Frames* frames) {
    if (disks.size() == 0) {
        SettleStats s;
        s.atRest = true;
        return s;
    }
    return Settler(disks, box, grains, rules, numerics, frames).run();
}

}  // namespace tapsim
