// Running averages, maxima and history of the step's phases (profile_stats.h).
#include "profile_stats.h"

#include <algorithm>

namespace tumble::testbed {

const std::vector<ProfileStats::Phase>& ProfileStats::Phases() {
    static const std::vector<Phase> phases = {
        {"step", &Profile::step},
        {"collide", &Profile::collide},
        {"solve", &Profile::solve},
        {"  islands", &Profile::islands},
        {"  prepare", &Profile::prepare},
        {"  integrate velocities", &Profile::integrateVelocities},
        {"  warm start", &Profile::warmStart},
        {"  solve constraints", &Profile::solveConstraints},
        {"  integrate positions", &Profile::integratePositions},
        {"  relax", &Profile::relax},
        {"  restitution", &Profile::restitution},
        {"  store impulses", &Profile::storeImpulses},
        {"  finalize", &Profile::finalize},
        {"continuous", &Profile::continuous},
        {"broad-phase", &Profile::broadphase},
    };
    return phases;
}

void ProfileStats::Reset() {
    *this = ProfileStats();
}

void ProfileStats::Push(std::vector<float>& history, float value) {
    if (history.size() == historyLength) history.erase(history.begin());
    history.push_back(value);
}

void ProfileStats::Add(const Profile& profile) {
    m_last = profile;
    for (const Phase& phase : Phases()) {
        m_sum.*phase.field += profile.*phase.field;
        m_max.*phase.field = std::max(m_max.*phase.field, profile.*phase.field);
    }
    ++m_count;
    Push(m_stepHistory, profile.step);
    Push(m_collideHistory, profile.collide);
    Push(m_solveHistory, profile.solve);
}

Profile ProfileStats::Average() const {
    Profile average{};
    if (m_count == 0) return average;
    for (const Phase& phase : Phases())
        average.*phase.field = m_sum.*phase.field / static_cast<float>(m_count);
    return average;
}

} // namespace tumble::testbed
