// The tournament tree against a plain linear scan on the same stream of updates.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "EventTree.h"
#include "Random.h"

using namespace tapsim;

TEST_CASE("event tree: the first event is always the earliest, ties to the lower index") {
    for (int n : {1, 2, 3, 7, 64, 1000}) {
        EventTree tree(n);
        std::vector<double> reference(n, std::numeric_limits<double>::infinity());
        RandomStream rng(1, StreamPurpose::Kick, static_cast<std::uint64_t>(n));
        for (int step = 0; step < 20000; ++step) {
            const int i = static_cast<int>(rng.next() % static_cast<std::uint64_t>(n));
            const double r = rng.uniform();
            // coarse times make ties frequent; some leaves go back to "never"
            const double t = r < 0.1 ? std::numeric_limits<double>::infinity() : std::floor(r * 20);
            tree.set(i, t);
            reference[i] = t;
            int best = 0;
            for (int k = 1; k < n; ++k)
                if (reference[k] < reference[best]) best = k;
            REQUIRE(tree.firstTime() == reference[best]);
            if (reference[best] != std::numeric_limits<double>::infinity()) REQUIRE(tree.first() == best);
        }
    }
}
