"""Excitations: ground-motion records (files and bundled) and synthetic inputs.

* `Record`: a uniformly sampled acceleration in m/s^2 with name, step, source units, PGA,
  duration and provenance; `Record.scaled` (the seed's 0.4), `Record.time_scaled`,
  `Record.resampled`, `Record.ground_motion` (baseline-corrected velocity and displacement,
  for the backstepping laws that need x_g and xdot_g), `Record.plot`.
* `load`: PEER AT2 (NGA and older), one- or multi-column text, CSV; units required when the
  file does not state them.
* `bundled` / `list_bundled`: El Centro 1940, Loma Prieta 1989, Northridge 1994 and
  companions, shipped with their provenance (``data/PROVENANCE.md``).
* Intensity measures: `response_spectrum` (elastic spectra by the Nigam-Jennings
  recurrence), `pga`, `pgv`, `pgd`, `arias_intensity`, `significant_duration`, `cav`;
  scaling to a target Sa(T1) or spectrum (`scale_to_sa`, `scale_to_spectrum`,
  `asce7_spectrum`).
* Record sets: `record_set` (the FEMA P695 far-field and near-field sets, bundled, or a
  folder of AT2 files, `load_folder`), `p695_metadata`.
* Synthetic: `sine`, `chirp`, `stepped_sine` (the suspension tests of 5.4.2), `white_noise`
  (band-limited), `kanai_tajimi` (stochastic ground motion) with `envelopes`.

Examples
--------
>>> from mrctl import records
>>> rec = records.bundled("el-centro").scaled(0.4).resampled(5e-4)
>>> rec.dt, round(rec.pga_g, 4)
(0.0005, 0.1123)
"""

from __future__ import annotations

from . import envelopes
from .baseline import GroundMotion
from .bundle import bundled, list_bundled
from .intensity import arias_intensity, cav, husid, pga, pgd, pgv, significant_duration
from .loader import load
from .record import Record
from .scaling import ScaledSet, asce7_spectrum, scale_to_sa, scale_to_spectrum
from .sets import RecordSet, load_folder, p695_metadata, record_set, record_sets
from .spectrum import Spectrum, response_spectrum
from .stochastic import kanai_tajimi, kanai_tajimi_psd
from .synthetic import chirp, sine, stepped_sine, white_noise
from .units import G0, canonical_units

__all__ = [
    "Record", "GroundMotion", "load", "bundled", "list_bundled", "sine", "chirp",
    "stepped_sine", "white_noise", "kanai_tajimi", "kanai_tajimi_psd", "envelopes", "G0",
    "canonical_units", "Spectrum", "response_spectrum", "pga", "pgv", "pgd", "arias_intensity",
    "husid", "significant_duration", "cav", "ScaledSet", "scale_to_sa", "scale_to_spectrum",
    "asce7_spectrum", "RecordSet", "record_set", "record_sets", "load_folder", "p695_metadata",
]
