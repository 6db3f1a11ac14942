// Tuning constants (the book's Section 5.3: the engine is tuned for moving objects of 0.1-10 m).
// The values are Box2D 2.x's, which the book's programs were written against.
#pragma once

#include <cstdint>

#include "tumble/math.h"

namespace tumble {

/// Length units per metre (Box2D 2.4's b2_lengthUnitsPerMeter): Tumble works in metres.
inline constexpr float lengthUnitsPerMeter = 1.0f;
/// A length beyond any scene (m) (Box2D 2.4's b2_huge): the upper clamp of distance-joint lengths.
inline constexpr float huge = 100000.0f * lengthUnitsPerMeter;

// ---- Collision ----

/// The most points in a contact manifold (two for a face against a face).
inline constexpr int32_t maxManifoldPoints = 2;
/// The most vertices of a convex polygon.
inline constexpr int32_t maxPolygonVertices = 8;
/// Fat AABBs in the dynamic tree are this much larger than the shape on each side (m), so that a small
/// motion does not move the proxy.
inline constexpr float aabbExtension = 0.1f;
/// A moving proxy's fat AABB is stretched along its last step's displacement by this multiple, predicting the
/// next step's motion (Box2D 2.4: 4, over the step's swept box; docs/dynamic-tree.md has the measurements).
inline constexpr float aabbMultiplier = 1.0f;
/// The collision and constraint tolerance (m): contacts may overlap this much, so that they persist.
inline constexpr float linearSlop = 0.005f;
/// The angular tolerance (rad).
inline constexpr float angularSlop = 2.0f / 180.0f * pi;
/// The solver keeps contact points this far apart (m), plus the distance the bodies can close in a step
/// (speculative points: the bodies are met where they arrive).
inline constexpr float speculativeDistance = 4.0f * linearSlop;
/// The skin around polygons (m): contacts are created before shapes actually touch.
inline constexpr float polygonRadius = 2.0f * linearSlop;
/// The most sub-steps in continuous collision for one body per step.
inline constexpr int32_t maxSubSteps = 8;

// ---- Dynamics ----

/// The most contacts handled in one time-of-impact event.
inline constexpr int32_t maxTOIContacts = 32;
/// Relative approach speed (m/s) below which collisions are inelastic (restitution is ignored).
inline constexpr float velocityThreshold = 1.0f;
/// The largest position correction per step (m), so that deep overlaps resolve without overshooting.
inline constexpr float maxLinearCorrection = 0.2f;
/// The largest angular correction per step (rad).
inline constexpr float maxAngularCorrection = 8.0f / 180.0f * pi;
/// The largest translation of a body in one step (m); caps velocity for numerical safety.
inline constexpr float maxTranslation = 2.0f;
inline constexpr float maxTranslationSquared = maxTranslation * maxTranslation;
/// The largest rotation of a body in one step (rad).
inline constexpr float maxRotation = 0.5f * pi;
inline constexpr float maxRotationSquared = maxRotation * maxRotation;
/// How fast overlap is resolved in the position phase: the fraction removed per iteration (Baumgarte).
inline constexpr float baumgarte = 0.2f;
/// The same fraction for the time-of-impact sub-step solver.
inline constexpr float toiBaumgarte = 0.75f;

// ---- Ranges of accepted input (docs/api-contract.md) ----
// Beyond these, finite values multiply into infinities (mass = density * area, inertia = mass * length^2, boxes
// = position + size): every public call that takes one of these quantities refuses a value outside its range
// with an error naming the call and the value.

/// The largest coordinate or length (m): body positions, shape vertices, centres and radii, ShiftOrigin.
inline constexpr float maxWorldCoordinate = 1.0e6f;
/// The largest angle (rad) a body or a joint's reference angle, offset or limit may be given: float precision
/// beyond it is worse than a radian, and joint errors computed from such angles overflow.
inline constexpr float maxAngle = 1.0e6f;
/// The largest fixture density (kg/m^2).
inline constexpr float maxDensity = 1.0e6f;
/// The largest friction and restitution coefficients (fixtures and contacts).
inline constexpr float maxMaterialCoefficient = 1.0e3f;
/// The smallest mass (kg) of a dynamic body: below it 1/m makes the joints' mass matrices overflow (found by
/// fuzz_world: 5e-28 kg welded to the ground went NaN). SetMassData refuses less; fixtures that add up to less are
/// reported and the body gets this mass.
inline constexpr float minBodyMass = 1.0e-6f;
/// The largest mass (kg) and rotational inertia (kg m^2) Body::SetMassData takes.
inline constexpr float maxMass = 1.0e20f;
inline constexpr float maxInertia = 1.0e36f;
/// The largest linear (m/s) and angular (rad/s) speed a body may be given, and the largest change of either one
/// impulse may make.
inline constexpr float maxBodySpeed = 1.0e4f;
/// The largest linear (m/s^2) and angular (rad/s^2) acceleration the forces and torques on a body may add up to.
inline constexpr float maxAcceleration = 1.0e10f;
/// The largest gravity component (m/s^2) and gravity scale.
inline constexpr float maxGravity = 1.0e6f;
inline constexpr float maxGravityScale = 1.0e6f;
/// A spring's natural frequency (Hz) -- joint springs, World::SetContactTuning / SetJointTuning, rope springs -- is
/// 0 where that means rigid, else in [minSpringHertz, maxSpringHertz], and its damping ratio in [0,
/// maxDampingRatio]: a denormal frequency or one of 1e30 Hz, or a ratio of 3e38, made the softness NaN.
inline constexpr float minSpringHertz = 1.0e-6f;
inline constexpr float maxSpringHertz = 1.0e6f;
inline constexpr float maxDampingRatio = 1.0e6f;
/// Box2D 2.4's spring stiffness (N/m, or N m/rad for an angular spring) and damping (N s/m, N m s/rad): in [0,
/// maxSpringStiffness] and [0, maxSpringDamping]. Far above any spring a scene uses (a 1e6 kg body at 1 kHz is
/// 4e13 N/m) and far enough below float's 3.4e38 that k/m, c/m and the impulses stay finite. The solver also
/// keeps the frequency and ratio they make on a row's mass within the ranges above, since that mass changes.
inline constexpr float maxSpringStiffness = 1.0e30f;
inline constexpr float maxSpringDamping = 1.0e30f;
/// World::Step's time step (s) is 0 (collision only) or in [minTimeStep, maxTimeStep]: a smaller one makes the
/// solver's 1/h^2 overflow, a larger one is no simulation.
inline constexpr float minTimeStep = 1.0e-6f;
inline constexpr float maxTimeStep = 1.0f;

// ---- Sleep ----

/// How long a body must rest before it sleeps (s).
inline constexpr float timeToSleep = 0.5f;
/// A body moving slower than this (m/s) counts as resting.
inline constexpr float linearSleepTolerance = 0.01f;
/// A body turning slower than this (rad/s) counts as resting.
inline constexpr float angularSleepTolerance = 2.0f / 180.0f * pi;

} // namespace tumble
