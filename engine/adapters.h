// Every Bullet adapter of towsim in one include, for hosts that want them all: the solver
// shortcut and contact-free world, the host frame, the clock and impulse buffer, and the actions.
//
// Step-order contract: Bullet calls actions after it has integrated positions, in the order they
// were added. Every adapter reads body states and puts its impulse F·dt into an ImpulseBuffer;
// the buffer, added last, applies them all at once. So all adapters see the same post-step
// state whatever their order (an adapter applying its impulse at once would change the velocity
// the next one reads), and the forces act over the next step (semi-implicit Euler).
// Add a ClockAction first so that all adapters agree on t, and the ImpulseBuffer last.
#pragma once

#include "towsim/engine/added_mass_split.h"
#include "towsim/engine/catenary_cable_action.h"
#include "towsim/engine/clock.h"
#include "towsim/engine/contact_free_bullet.h"
#include "towsim/engine/contact_free_world.h"
#include "towsim/engine/gravity_action.h"
#include "towsim/engine/host_frame.h"
#include "towsim/engine/hydro_body_action.h"
#include "towsim/engine/hydro_body_action_3d.h"
#include "towsim/engine/impulse_buffer.h"
#include "towsim/engine/joint_solver.h"
#include "towsim/engine/lumped_cable_action.h"
#include "towsim/engine/track_autopilot_action.h"
#include "towsim/engine/weight_drive_action.h"
