// The joint factory World::CreateJoint calls. The joint types are the next piece of work (Section 6.6): each one
// adds its case here, allocating sizeof(ItsJoint) from the allocator, placement-constructing it from its
// definition and recording the size in m_allocationSize so that the world can free it.
#include "tumble/error.h"
#include "tumble/joint.h"

namespace tumble {

Joint* CreateJointOfType(const JointDef* def, BlockAllocator* allocator) {
    (void)allocator;
    TUMBLE_ERROR("World::CreateJoint", "joint type %d is not implemented yet; no joint created", int(def->type));
    return nullptr;
}

} // namespace tumble
