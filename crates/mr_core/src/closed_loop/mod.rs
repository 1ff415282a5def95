//! The closed-loop engine: a linear (or yielding) structure with MR dampers (4.12, 4.15), driven by
//! a ground acceleration record and a sampled controller, integrated with RK4 as in
//! the seed's simulations (4.3.6), with the performance indices of Table 5.1.
//!
//! One concept a file: the settings ([`settings`]), the right-hand side ([`rhs`]),
//! the step ([`integrate`]), the loop ([`stepper`]), caller-driven stepping
//! ([`stepping`]), what a run keeps ([`outputs`]), the devices ([`damper_set`],
//! [`devices`]), the plant, ground, sensors, failures, actuator, indices and batch;
//! what a yielding structure's run reports of its stories ([`yielding`]).
//! what keeps a run honest: the plausibility bound ([`plausibility`]) and stopping
//! from outside ([`interrupt`]); many runs of one topology in SIMD lanes ([`lanes`]).

pub mod actuator;
pub mod batch;
pub mod controller;
pub mod damper_set;
pub mod devices;
pub mod failure;
pub mod ground;
pub mod indices;
pub(crate) mod integrate;
pub mod interrupt;
pub(crate) mod lanes;
pub mod outputs;
pub mod plant;
pub mod plausibility;
pub(crate) mod rhs;
pub mod sensor;
pub mod settings;
pub mod stepper;
pub mod stepping;
pub mod transfer_function;
pub(crate) mod yielding;

pub use actuator::{Actuator, Block, Piston, RthtActuator};
pub use batch::{run_case, simulate_batch, BatchError, Case, CaseResult};
pub use controller::{
    check_period, clip_command, Controller, Measurements, Passive, RunContext, Scheduled,
};
pub use damper_set::{Damper, DamperSet, ScaledDamper};
pub use devices::{ExternalForce, IdealActuator};
pub use failure::Failure;
pub use ground::GroundMotion;
pub use indices::{j1, j2, Indices, G};
pub use lanes::width as lane_width;
pub use outputs::{ClosedLoopResult, Peaks};
pub use plant::Plant;
pub use sensor::{Channel, Delay, Prng, SensorPath, Sensors};
pub use settings::{steps_per_sample, Settings, RK4_STABILITY};
pub use stepper::simulate;
pub use stepping::{ClosedLoop, Excitation, Snapshot};
pub use transfer_function::{poly_mul, StateSpace};
