//! Semiactive controllers behind the closed loop's [`Controller`] trait (issues 4-5).
//!
//! Building blocks shared by the laws: measured [`outputs`] (which channels a law
//! reads), a discrete linear system [`lti`] (estimators, compensators), the voltage
//! laws that turn a desired force into a command ([`voltage_law`]: clipped, modified
//! clipped, Bouc-Wen inversion with a `z` observer), and the linear-feedback
//! controller that chains them ([`linear_feedback`]: clipped-optimal, QFT, H2/Hinf).
//! The laws of Jansen & Dyke's (2000) comparison that need no model: maximum energy
//! dissipation and modulated homogeneous friction; and [`estimated`], which feeds a
//! state law from a Kalman filter instead of the measured state.
//!
//! [`Controller`]: crate::closed_loop::Controller

pub mod adaptive_backstepping;
pub mod backstepping;
pub mod bang_bang;
pub mod estimated;
pub mod linear_feedback;
pub mod lti;
pub mod lyapunov;
pub mod maximum_energy_dissipation;
pub mod modulated_homogeneous_friction;
pub mod observer;
pub mod outputs;
pub mod sliding_mode;
pub mod voltage_law;

pub use adaptive_backstepping::AdaptiveBackstepping;
pub use backstepping::Backstepping;
pub use bang_bang::BangBang;
pub use estimated::Estimated;
pub use linear_feedback::LinearFeedback;
pub use lti::DiscreteLti;
pub use lyapunov::Lyapunov;
pub use maximum_energy_dissipation::MaximumEnergyDissipation;
pub use modulated_homogeneous_friction::ModulatedHomogeneousFriction;
pub use observer::BoucWenObserver;
pub use outputs::{Output, Outputs};
pub use sliding_mode::SlidingMode;
pub use voltage_law::VoltageLaw;
