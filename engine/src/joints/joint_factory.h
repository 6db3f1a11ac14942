// The joints' creation, called by World::CreateJoint (Section 6.6).
#pragma once

namespace tumble {

class BlockAllocator;
class Joint;
class World;
struct JointDef;

/// Checks a definition (bodies set, distinct, of this world; the type's own fields) and creates the joint with its
/// solver data in one allocator block; nullptr, with an error naming World::CreateJoint, for a bad definition or a
/// type that is not one of the eleven.
Joint* CreateJointOfType(const JointDef* def, const World* world, BlockAllocator* allocator);

/// A joint that means nothing without `joint` and is destroyed with it, or nullptr: the first gear coupling a
/// revolute or prismatic joint (Box2D leaves the gear dangling). World::DestroyJoint destroys these first.
Joint* FirstDependentJoint(Joint* joint);

} // namespace tumble
