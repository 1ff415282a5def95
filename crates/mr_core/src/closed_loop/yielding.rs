//! What a run on a yielding structure reports of its stories: the peak ductility and
//! the dissipated hysteretic energy of each story (the story springs and their states
//! are [`crate::structures::Stories`], last in the loop state).

use super::actuator::Actuator;
use super::damper_set::DamperSet;
use super::outputs::ClosedLoopResult;
use super::plant::Plant;
use super::rhs::story_offset;
use crate::structures::{EventStepper, Layout};

/// Into `r`: each story's peak ductility (its peak drift over every step, already in
/// `r`, over its yield drift; NaN for a linear story), its dissipated hysteretic
/// energy at the state `y`, and the bilinear events located. Nothing for a linear
/// structure.
pub(crate) fn story_measures(
    plant: &Plant,
    dampers: &DamperSet,
    actuator: &Actuator,
    y: &[f64],
    events: &Option<(EventStepper, Layout)>,
    r: &mut ClosedLoopResult,
) {
    let Some(stories) = plant.stories() else {
        return;
    };
    let n = plant.n();
    let rtht = match actuator {
        Actuator::Ideal => None,
        Actuator::Rtht(a) => Some(a.as_ref()),
    };
    let o = story_offset(plant, dampers, rtht);
    let (q, s) = (&y[..n], &y[o..]);
    r.peaks.ductility = r
        .peaks
        .drift
        .iter()
        .zip(stories.yield_drifts())
        .map(|(d, d_y)| d / d_y)
        .collect();
    r.peaks.energy = vec![0.0; n];
    stories.energies(q, s, &mut r.peaks.energy);
    r.n_events = events.as_ref().map_or(0, |(e, _)| e.n_events);
}
