// The joints' part of the soft step (spec/solver.md): the world calls these for every joint of the awake set,
// and a switch over the joint type dispatches to the joint's own functions. Order in a step:
//   PrepareJoint once; per substep WarmStartJoint, SolveJoint(useBias = true), and after the positions are
//   integrated SolveJoint(useBias = false) (the relax pass).
#pragma once

namespace tumble {

class Joint;
struct StepContext;

/// Anchors relative to the centres of mass, effective masses, spring softness, warm-start scaling.
void PrepareJoint(Joint* joint, StepContext* context);
/// Applies the accumulated impulses (per substep) to the bodies' states.
void WarmStartJoint(Joint* joint, StepContext* context);
/// One iteration over the joint's rows; with useBias the rigid rows are soft and push out position error.
void SolveJoint(Joint* joint, StepContext* context, bool useBias);

} // namespace tumble
