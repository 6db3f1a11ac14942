// The settings panel's values: how the testbed steps the world (Box2D v3 samples' settings, in Tumble's names).
#pragma once

#include <cstdint>

namespace tumble::testbed {

struct StepSettings {
    float hertz = 60.0f;          ///< steps per simulated second; each tick takes one step of 1 / hertz s
    int32_t subSteps = 4;         ///< World::Step(dt, subSteps): Step(1/60, 8, 3) of the book is 4
    float contactHertz = 30.0f;   ///< contact stiffness (Hz), World::SetContactTuning
    float contactDamping = 10.0f; ///< contact damping ratio
    float pushSpeed = 3.0f;       ///< fastest push-out of overlap (m/s)
    float jointHertz = 60.0f;     ///< rigid joint rows' stiffness (Hz), World::SetJointTuning
    float jointDamping = 2.0f;    ///< their damping ratio
    bool sleep = true;            ///< World::SetAllowSleeping
    bool warmStarting = true;     ///< World::SetWarmStarting
    bool continuous = true;       ///< World::SetContinuousPhysics
};

} // namespace tumble::testbed
