// The Ball and Spring Toy's bodies (Chapter 4): Verlet particles joined by springs and sticks that are
// relaxed with Gauss-Seidel, built into chains, a triangle, a square, wheels and Woodie the ragdoll.
// Render World units: pixels, y up, origin at the bottom-left; time in ticks (1/60 s), so velocities are
// pixels per tick. The toy manager that runs several bodies is in ball_spring.h.
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/math.h"

namespace tumble::classic {

/// The toy's constants (games.md section 2). Defaults are the book's values or ours where marked.
struct ToySettings {
    float width = 1024.0f;           ///< screen width, pixels (ours)
    float height = 768.0f;           ///< screen height, pixels (ours)
    float radius = 32.0f;            ///< particle radius, pixels; edges are the screen inset by this
    float gravity = 0.2f;            ///< subtracted from y every tick, pixels per tick^2
    float edgeRestitution = 0.8f;    ///< Verlet bounce off the screen edges
    float soundSpeed = 2.0f;         ///< an edge hit makes a sound above this speed into the wall, pixels per tick
    int iterations = 7;              ///< relaxation passes per tick (ours): few feel springy, many stiff
    float tolerance = 0.5f;          ///< a spring within this of its rest length is not relaxed, pixels
    float springyRestitution = 0.2f; ///< restitution of a springy body's springs (ours; <= 0.49 is springy)
    float stiffRestitution = 0.5f;   ///< restitution of a stiff body's sticks (ours; > 0.49 is stiff)
    float softRestitution = 0.05f;   ///< restitution of Woodie's 12 invisible shape-keeping springs (ours)
    float impulse = 10.0f;           ///< speed a poke gives every particle, pixels per tick (ours)
    float torque = 10.0f;            ///< speed a twist gives the body's edge particle, pixels per tick (ours)
    float mass = 1.0f;               ///< mass of each particle built by MakeBody (Exercise 4.1; 1 in the book)
    bool collideBodies = false;      ///< particle-particle collision between different bodies (Exercise 4.6)
};

/// A particle moved by Verlet integration: the velocity is implied by position - oldPosition.
struct Particle {
    Vec2 position;        ///< centre now, pixels
    Vec2 oldPosition;     ///< centre one tick ago, pixels
    float mass = 1.0f;    ///< relative mass: a heavier end moves less when a spring is relaxed (Exercise 4.1)
    float radius = 32.0f; ///< pixels

    /// The implied velocity, pixels per tick.
    Vec2 Velocity() const { return position - oldPosition; }
};

/// Which way a spring acts (Exercise 4.2).
enum class SpringMode : std::uint8_t {
    Both,         ///< pushes when compressed and pulls when stretched (the book's spring)
    ExpandOnly,   ///< only pushes its ends apart when shorter than its rest length (a strut; slack when stretched)
    ContractOnly, ///< only pulls its ends together when longer than its rest length (a rope; slack when compressed)
};

/// A spring or stick between two particles of the same body.
struct Spring {
    int a = 0;                ///< index of one end particle in its body
    int b = 0;                ///< index of the other end
    float restLength = 0.0f;  ///< the ends' distance at creation, pixels
    float restitution = 0.5f; ///< share of the error corrected per relaxation, each end; > 0.49 draws as a stick
    float minLength = 0.0f;   ///< never compressed below this, pixels; 0 = no limit (Exercise 4.3)
    SpringMode mode = SpringMode::Both;
    bool drawn = true; ///< false for Woodie's 12 soft springs and his hip bracer
    bool soft = false; ///< one of Woodie's 12 shape-keeping springs, which are meant to give (not drawn)

    /// True when this is drawn as a wooden stick rather than a coiled spring.
    bool IsStick() const { return restitution > 0.49f; }
};

/// The body types of games.md section 2, in the toy's cycle order.
enum class BodyKind : std::uint8_t { Chain2, Chain3, Chain4, Triangle, Square, Wheel5, Wheel6, Ragdoll };

/// Number of body kinds.
inline constexpr int bodyKindCount = 8;

/// "Chain2", "Triangle", "Ragdoll", ...
const char* BodyKindName(BodyKind kind);

/// Which sound an event asks the game to play.
enum class ToySound : std::uint8_t {
    Boing, ///< a springy (shiny ball) body hit something
    Thump, ///< a stiff (wooden) body hit something
    Ow,    ///< Woodie hit something
};

/// Something that happened in a tick that the game may want to play.
struct ToyEvent {
    ToySound sound = ToySound::Boing;
    int body = 0;       ///< index of the body in the toy
    int particle = 0;   ///< index of the particle in that body
    int otherBody = -1; ///< the other body for a particle-particle hit (Exercise 4.6), -1 for a screen edge
    Vec2 position;      ///< where, pixels
    float speed = 0.0f; ///< speed into the wall or the other particle, pixels per tick
};

/// A soft body: particles and the springs between them.
class Body {
  public:
    Body() = default;

    /// An empty custom body; add particles and springs.
    Body(BodyKind kind, bool stiff) : kind_(kind), stiff_(stiff) {}

    /// Adds a particle at rest at position; returns its index.
    int AddParticle(Vec2 position, float mass = 1.0f, float radius = 32.0f);

    /// Adds a spring between particles a and b whose rest length is their present distance; returns its
    /// index, or -1 (reported) when an index is out of range or a == b.
    int AddSpring(int a, int b, float restitution, bool drawn = true);

    /// Chooses the particle a torque (ApplyTorque) pushes. Out of range is reported and ignored.
    void SetEdgeParticle(int index);

    // ---- one tick, in the order the toy runs them ----

    /// Verlet for every particle: temp = pos; pos += pos - old; old = temp; pos.y -= gravity.
    void Move(const ToySettings& settings);

    /// Verlet bounce of every particle off the screen edges inset by its radius (restitution
    /// settings.edgeRestitution). Hits faster than settings.soundSpeed are appended to events, tagged with
    /// bodyIndex: Ow for a ragdoll, Thump for a stiff body, Boing for a springy one.
    void EdgeCollide(const ToySettings& settings, int bodyIndex, std::vector<ToyEvent>& events);

    /// One Gauss-Seidel pass over the springs (Section 4.x's Relax): a spring off its rest length by more than
    /// settings.tolerance moves both ends by delta * (1 - rest/length) * restitution, shared by mass, honouring
    /// its mode and minimum length; then both ends are clipped inside the screen. Returns the largest
    /// |length - rest| seen before correction, pixels.
    float Relax(const ToySettings& settings);

    // ---- the player's pokes ----

    /// Gives every particle the velocity magnitude * (cos angle, sin angle): old = pos - that. No deformation.
    void ApplyImpulse(float angle, float magnitude);

    /// Gives only the edge particle that velocity, which sets the body spinning.
    void ApplyTorque(float angle, float magnitude);

    /// Moves every particle by offset, keeping its velocity (pos and old move together).
    void Teleport(Vec2 offset);

    // ---- reading ----

    BodyKind Kind() const { return kind_; }
    /// True for the wooden version (sticks and wooden circles), false for shiny balls and coiled springs.
    bool IsStiff() const { return stiff_; }
    const std::vector<Particle>& Particles() const { return particles_; }
    const std::vector<Spring>& Springs() const { return springs_; }
    /// Mutable access for experiments and tests; keep indices valid.
    std::vector<Particle>& Particles() { return particles_; }
    std::vector<Spring>& Springs() { return springs_; }
    int EdgeParticle() const { return edgeParticle_; }

    /// The mean particle position, pixels.
    Vec2 Centre() const;
    /// The lowest and highest particle centre y, pixels.
    float Bottom() const;
    float Top() const;
    /// The largest particle speed |pos - old|, pixels per tick.
    float MaxSpeed() const;
    /// The largest | |pos[b] - pos[a]| - rest | over the springs, pixels; includeSoft = false leaves out
    /// Woodie's soft springs (which give by design) and measures only his bones and bracers.
    float MaxRestError(bool includeSoft = true) const;

    /// Spring drawing: the midpoint of its ends, pixels.
    Vec2 SpringCentre(int spring) const;
    /// Spring drawing: atan2 of the end-to-end vector, radians.
    float SpringAngle(int spring) const;
    /// Spring drawing: the present end-to-end length, pixels (x-scale = this / sprite length).
    float SpringLength(int spring) const;
    /// Wooden circles are drawn rotated with the first drawn stick that ends on them: that stick's angle,
    /// radians, or 0 for a particle with none.
    float ParticleAngle(int particle) const;

  private:
    BodyKind kind_ = BodyKind::Chain2;
    bool stiff_ = false;
    int edgeParticle_ = 0;
    std::vector<Particle> particles_;
    std::vector<Spring> springs_;
};

/// Builds one of the body types of games.md section 2 centred on centre, at rest, its springs' restitution
/// from settings (springy or stiff), every particle of mass settings.mass and radius settings.radius:
/// - Chain2/3/4: 2, 3, 4 balls 100 px apart in a line tilted 0.5 rad (ours), one spring between neighbours;
/// - Triangle: equilateral, side 150 (ours), 3 sides;
/// - Square: side 150 (ours), 4 sides plus both cross braces;
/// - Wheel5/Wheel6: a hub and 5 or 6 rim balls at radius 120 (ours): rim plus spokes (10 and 12 springs);
/// - Ragdoll: Woodie, 14 points and 29 constraints (11 bones, 6 bracers, 12 soft springs; see docs/classic.md).
/// The non-ragdoll shapes are turned by 0.3 rad (ours) so they land on a corner and tumble.
/// The edge particle is a rim ball (or the last ball of a chain, Woodie's head).
Body MakeBody(BodyKind kind, bool stiff, Vec2 centre, const ToySettings& settings = {});

/// Woodie's 14 points, as indices into his body's particles.
enum RagdollPoint : int {
    ragdollHead,
    ragdollSternum,
    ragdollLeftShoulder,
    ragdollRightShoulder,
    ragdollLeftElbow,
    ragdollRightElbow,
    ragdollLeftHand,
    ragdollRightHand,
    ragdollLeftHip,
    ragdollRightHip,
    ragdollLeftKnee,
    ragdollRightKnee,
    ragdollLeftFoot,
    ragdollRightFoot,
    ragdollPointCount
};

} // namespace tumble::classic
