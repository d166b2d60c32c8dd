// The event calendar: a complete binary tournament tree over one leaf per
// disk, each leaf holding the time of that disk's next event. Every node
// holds its winner's time beside its index, so an update compares the two
// children in place, without reading the leaves. The root names the disk
// whose event comes first. Changing one leaf costs O(log N); there are no
// stale entries in the tree itself (a disk has exactly one leaf), and an
// event that refers to a partner is checked against the partner's collision
// counter when it comes up (see Settler).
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
        node_.resize(2 * static_cast<std::size_t>(leaves_));
        for (int i = 0; i < leaves_; ++i) node_[leaves_ + i] = {std::numeric_limits<double>::infinity(), i};
        for (int k = leaves_ - 1; k >= 1; --k) node_[k] = better(node_[2 * k], node_[2 * k + 1]);
    }

    void set(int i, double t) {
        int k = leaves_ + i;
        node_[k].time = t;
        for (k /= 2; k >= 1; k /= 2) {
            const Node w = better(node_[2 * k], node_[2 * k + 1]);
            if (w.index == node_[k].index && w.time == node_[k].time) break;  // nothing above can change
            node_[k] = w;
        }
    }

    int first() const { return node_[1].index; }
    double firstTime() const { return node_[1].time; }
    double time(int i) const { return node_[leaves_ + i].time; }

private:
    struct Node {
        double time;
        int index;
    };
    // The left child holds the lower indices, so a tie goes to it.
    static Node better(const Node& a, const Node& b) { return b.time < a.time ? b : a; }
    int leaves_;
    std::vector<Node> node_;
};

}  // namespace tapsim
