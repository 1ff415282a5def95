//! # mr_core
//!
//! The plain-Rust core of **mrctl**: ODE integrators and the magnetorheological (MR)
//! damper models of Zapateiro (2009), "Semiactive control of structures with MR dampers"
//! (the seed; equation numbers below are the seed's unless stated otherwise).
//!
//! Units are SI throughout: m, s, N, kg, V (A for current-driven models).
//! This crate has no Python dependency; `crates/mr_py` binds it as `mrctl._core`.

pub mod closed_loop;
pub mod control;
pub mod dampers;
pub mod error;
pub mod ode;
pub mod structures;
pub mod suspension;

pub use error::{MrError, MrResult};
