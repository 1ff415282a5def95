//! The semiactive suspension rig of the seed's 4.4 (INTECO SAS) with the RD-1097-01
//! damper: the rig's equations (4.36-4.51), its eccentric-wheel road input, a
//! fixed-step RK4 simulation from the static equilibrium, and its controllers:
//! backstepping (5.50-5.62), skyhook (Karnopp et al. 1974) and groundhook (Valasek et
//! al. 1997).

pub mod backstepping;
pub mod eccentric;
pub mod groundhook;
pub mod rig;
pub mod simulate;
pub mod skyhook;

pub use backstepping::SuspensionBackstepping;
pub use eccentric::eccentric_input;
pub use groundhook::Groundhook;
pub use rig::{RigOutputs, RigParameters, SuspensionRig};
pub use simulate::{simulate, simulate_controlled, RigHistories};
pub use skyhook::{HookLaw, Skyhook};
