//! `mrctl._core`: PyO3 bindings of `mr_core`. This layer only validates what Python
//! can get wrong in types, converts (`convert.rs`), calls the core with the GIL
//! released, and maps core errors to `mrctl.exceptions` (all in `errors.rs`).
//! Damper models (`dampers/`) and controllers (`controllers/`) are typed classes
//! holding their core models and laws; the closed loop extracts them by type.

use pyo3::prelude::*;

mod actuator;
mod closed_loop;
mod controllers;
mod convert;
#[macro_use]
mod dampers;
mod errors;
mod interrupt;
mod stepping;
mod structures;
mod suspension;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    dampers::register(m)?;
    controllers::register(m)?;
    suspension::register(m)?;
    structures::register(m)?;
    m.add_function(wrap_pyfunction!(closed_loop::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(closed_loop::simulate_batch, m)?)?;
    m.add_function(wrap_pyfunction!(closed_loop::lane_width, m)?)?;
    m.add_class::<stepping::ClosedLoopPy>()?;
    m.add_function(wrap_pyfunction!(actuator::state_space, m)?)?;
    m.add_function(wrap_pyfunction!(actuator::rtht_actuator_blocks, m)?)?;
    Ok(())
}
