//! The core model inside a Python damper object, for the closed-loop engine.

use mr_core::closed_loop::Damper;
use pyo3::prelude::*;

/// The core model of `obj`: a `mrctl._core` damper or device class instance, or an
/// object (a `mrctl.dampers` / `mrctl.devices` wrapper) whose `_model` attribute is
/// one; `None` otherwise (the NARX model, whose state is not fixed-size, is not a
/// closed-loop damper).
pub(crate) fn core_damper(obj: &Bound<'_, PyAny>) -> Option<Damper> {
    if let Some(d) = direct(obj) {
        return Some(d);
    }
    let inner = obj.getattr("_model").ok()?;
    direct(&inner)
}

/// The core model of a `mrctl._core` damper class instance.
fn direct(obj: &Bound<'_, PyAny>) -> Option<Damper> {
    macro_rules! try_class {
        ($($py:ty => $variant:ident),* $(,)?) => {
            $(
                if let Ok(d) = obj.cast::<$py>() {
                    return Some(Damper::$variant(d.get().inner));
                }
            )*
        };
    }
    try_class!(
        super::bouc_wen::BoucWenPy => BoucWen,
        super::bingham::BinghamPy => Bingham,
        super::extended_bingham::ExtendedBinghamPy => ExtendedBingham,
        super::spencer_bouc_wen::SpencerBoucWenPy => SpencerBoucWen,
        super::gavin::GavinPy => Gavin,
        super::guo::GuoPy => Guo,
        super::dahl::DahlPy => Dahl,
        super::lugre::LuGrePy => LuGre,
        super::suspension_tanh::SuspensionTanhPy => SuspensionTanh,
        super::friction_isolator::FrictionIsolatorPy => FrictionIsolator,
        super::devices::IdealActuatorPy => IdealActuator,
        super::devices::ExternalForcePy => External,
    );
    None
}
