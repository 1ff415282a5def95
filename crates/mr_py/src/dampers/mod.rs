//! Python classes of the damper models. Each model's file builds its class with
//! [`damper_pyclass!`], which adds the methods every model shares.

use pyo3::prelude::*;

#[macro_use]
pub(crate) mod common;

mod bingham;
mod bouc_wen;
mod dahl;
mod devices;
mod extended_bingham;
mod extract;
mod friction_isolator;
mod gavin;
mod guo;
mod lugre;
mod narx;
mod spencer_bouc_wen;
mod suspension_tanh;

pub(crate) use extract::core_damper;

/// Add every damper class to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<bouc_wen::BoucWenPy>()?;
    m.add_class::<gavin::GavinPy>()?;
    m.add_class::<dahl::DahlPy>()?;
    m.add_class::<lugre::LuGrePy>()?;
    m.add_class::<narx::NarxPy>()?;
    m.add_class::<suspension_tanh::SuspensionTanhPy>()?;
    m.add_class::<bingham::BinghamPy>()?;
    m.add_class::<extended_bingham::ExtendedBinghamPy>()?;
    m.add_class::<guo::GuoPy>()?;
    m.add_class::<spencer_bouc_wen::SpencerBoucWenPy>()?;
    m.add_class::<friction_isolator::FrictionIsolatorPy>()?;
    m.add_class::<devices::IdealActuatorPy>()?;
    m.add_class::<devices::ExternalForcePy>()?;
    Ok(())
}
