//! `mrctl._core`: PyO3 bindings of `mr_core`. This layer only validates what Python
//! can get wrong in types, converts, calls the core with the GIL released, and maps
//! core errors to `mrctl.exceptions` (all in `errors.rs`).

use pyo3::prelude::*;

mod actuator;
mod closed_loop;
mod controllers;
mod convert;
mod dampers;
mod errors;
mod structures;
mod suspension;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    dampers::register(m)?;
    suspension::register(m)?;
    structures::register(m)?;
    m.add_function(wrap_pyfunction!(closed_loop::simulate_closed_loop, m)?)?;
    m.add_function(wrap_pyfunction!(closed_loop::simulate_batch, m)?)?;
    m.add_function(wrap_pyfunction!(
        controllers::samples::controller_samples,
        m
    )?)?;
    m.add_function(wrap_pyfunction!(actuator::state_space, m)?)?;
    m.add_function(wrap_pyfunction!(actuator::rtht_actuator_blocks, m)?)?;
    Ok(())
}
