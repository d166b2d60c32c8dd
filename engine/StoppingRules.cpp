#include "StoppingRules.h"

#include <algorithm>

namespace tapsim {

namespace {
constexpr double kNoInterval = std::numeric_limits<double>::infinity();
}

StoppingBook::StoppingBook(int n, const StoppingRules& rules)
    : rules_(rules), history_(static_cast<std::size_t>(n)),
      ringLength_(rules.netCollisions) {
    ring_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(ringLength_));
}

double StoppingBook::tauTr() const {
    if (rules_.tauTrReading == TauTrReading::Fixed) return rules_.tauTr;
    return longCount_ == 0 ? 0.0 : rules_.tauTrFactor * (longSum_ / static_cast<double>(longCount_));
}

StopAction StoppingBook::afterCollision(int i, double now, int partner, bool immovable, double eTrans,
                                        double eRot) {
    History& h = history_[static_cast<std::size_t>(i)];
    const bool quiet = eTrans < rules_.energyTranslational && eRot < rules_.energyRotational;
    h.quiet = quiet ? h.quiet + 1 : 0;
    const double interval = h.lastCollision >= 0 ? now - h.lastCollision : kNoInterval;
    return study(i, h, now, interval, partner, immovable);
}

bool StoppingBook::ringSpansLess(int i, History& h, double now, int size, double span) {
    double* ring = &ring_[static_cast<std::size_t>(i) * static_cast<std::size_t>(ringLength_)];
    if (h.ringSize < size) {
        ring[(h.ringHead + h.ringSize++) % size] = now;
    } else {
        ring[h.ringHead] = now;
        h.ringHead = (h.ringHead + 1) % size;
    }
    if (h.ringSize < size || now - ring[h.ringHead] >= span) return false;
    h.ringSize = 0;
    h.ringHead = 0;
    return true;
}

// The study's rule. A chain is a run of consecutive collisions with one
// immovable body, each after an interval below tau_tr (the first of them
// after any interval). When a chain exceeds detachCollisions collisions the
// disk is detached; while its intervals then stay below tau_tr (whoever the
// partner), each collision slows it down by 3; after maxSlowdowns of them it
// is stopped outright. An interval of at least tau_tr ends the run.
// The safety net sees every other run: netCollisions collisions within
// netSpan that are not the study's (not a chain of that length, not a run it
// is ending) slow the disk down by 3, up to maxSlowdowns per run of
// intervals below netSpan, then stop it outright.
StopAction StoppingBook::study(int i, History& h, double now, double interval, int partner, bool immovable) {
    const double tau = tauTr();
    const bool shortInterval = interval < tau;
    if (rules_.tauTrReading == TauTrReading::RunningMean && !shortInterval && interval != kNoInterval) {
        longSum_ += interval;
        ++longCount_;
    }
    if (!shortInterval) costs_.studyCollisions += h.study.end();
    if (!(interval < rules_.netSpan)) costs_.netCollisions += h.net.end();
    h.chain = immovable ? (partner == h.lastPartner && shortInterval ? h.chain + 1 : 1) : 0;
    h.lastPartner = partner;
    h.lastCollision = now;
    h.study.note();
    h.net.note();

    if (h.quiet >= rules_.quietCollisions) return StopAction::StopByEnergy;
    if (h.study.active)
        return ++h.study.slowdowns > rules_.maxSlowdowns ? StopAction::StopOutright : StopAction::SlowDown;
    if (h.chain > rules_.detachCollisions) {
        h.study.start(h.chain);
        h.chain = 0;
        h.ringSize = h.ringHead = 0;
        return StopAction::Detach;
    }
    if (!ringSpansLess(i, h, now, rules_.netCollisions, rules_.netSpan)) return StopAction::Continue;
    if (h.chain >= rules_.netCollisions) return StopAction::Continue;  // the study's chain: not the net's
    if (!h.net.active) h.net.start(rules_.netCollisions);
    return ++h.net.slowdowns > rules_.maxSlowdowns ? StopAction::NetStopOutright : StopAction::NetSlowDown;
}

void StoppingBook::stopped(int i) {
    History& h = history_[static_cast<std::size_t>(i)];
    costs_.studyCollisions += h.study.end();
    costs_.netCollisions += h.net.end();
}

}  // namespace tapsim
