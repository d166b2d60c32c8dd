// The event calendar: a complete binary tournament tree over one leaf per
// disk, each leaf holding the time of that disk's next event. The root names
// the disk whose event comes first. Changing one leaf costs O(log N); there
// are no stale entries in the tree itself (a disk has exactly one leaf), and
// an event that refers to a partner is checked against the partner's
// collision counter when it comes up (see Settler).
//
// Ties are broken towards the lower disk index, so the order of events is a
// pure function of the times: deterministic.
#pragma once

#include <limits>
#include <vector>

namespace tapsim {

class EventTree {
public:
    explicit EventTree(int n) : leaves_(1) {
        while (leaves_ < n) leaves_ *= 2;
        time_.assign(leaves_, std::numeric_limits<double>::infinity());
        winner_.assign(2 * leaves_, 0);
        for (int i = 0; i < leaves_; ++i) winner_[leaves_ + i] = i;
        for (int k = leaves_ - 1; k >= 1; --k) winner_[k] = better(winner_[2 * k], winner_[2 * k + 1]);
    }

    void set(int i, double t) {
        time_[i] = t;
        for (int k = (leaves_ + i) / 2; k >= 1; k /= 2) {
            const int w = better(winner_[2 * k], winner_[2 * k + 1]);
            if (winner_[k] == w && w != i) break;  // nothing above can change
            winner_[k] = w;
        }
    }

    int first() const { return winner_[1]; }
    double firstTime() const { return time_[winner_[1]]; }
    double time(int i) const { return time_[i]; }

private:
    int better(int a, int b) const { return time_[b] < time_[a] ? b : a; }
    int leaves_;
    std::vector<double> time_;
    std::vector<int> winner_;
};

}  // namespace tapsim
