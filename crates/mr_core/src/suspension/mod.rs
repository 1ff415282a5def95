//! The semiactive suspension rig of the seed's 4.4 (INTECO SAS) with the RD-1097-01
//! damper: the rig's equations (4.36-4.51), its eccentric-wheel road input, and a
//! fixed-step RK4 simulation from the static equilibrium.

pub mod backstepping;
pub mod eccentric;
pub mod rig;
pub mod simulate;

pub use backstepping::SuspensionBackstepping;
pub use eccentric::eccentric_input;
pub use rig::{RigOutputs, RigParameters, SuspensionRig};
pub use simulate::{simulate, simulate_controlled, RigHistories};
