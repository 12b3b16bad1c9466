"""Columns stored at the output samples: applied controls and outputs (γ, μ, ψ̇, h, ρ, ground speed …)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from airship_cli.model.atmosphere import isa_density
from airship_cli.model.names import CONTROL_NAMES, N_CONTROLS, N_STATES, OUTPUT_NAMES, OUTPUT_UNITS, X_E, Y_E, Z_E
from airship_cli.model.outputs import outputs
from airship_cli.simulation.controls import saturation_fraction
from airship_cli.simulation.disturbances import gust_samples

EXTRA_OUTPUTS = (("ground_speed", "m/s"), ("climb_rate", "m/s"), ("gust_u", "m/s"), ("gust_v", "m/s"),
                 ("gust_w", "m/s"))


@dataclass(frozen=True)
class Columns:
    controls: np.ndarray        # (n, N_CONTROLS) applied
    saturated: np.ndarray       # (N_CONTROLS,) fraction of samples clipped
    density: np.ndarray         # (n,)
    outputs: np.ndarray         # (n, k)
    control_names: tuple[str, ...]
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]


def sampled_columns(run, rhs, raw, law, vehicle, disturbances, airspeed0: float) -> Columns:
    n = run.t.size
    names = tuple(OUTPUT_NAMES) + tuple(e[0] for e in EXTRA_OUTPUTS)
    units = tuple(OUTPUT_UNITS) + tuple(e[1] for e in EXTRA_OUTPUTS)
    if n == 0:
        return Columns(np.zeros((0, N_CONTROLS)), np.zeros(N_CONTROLS), np.zeros(0), np.zeros((0, len(names))),
                       tuple(CONTROL_NAMES), names, units)
    altitude = -run.y[:, Z_E]
    density = np.array([isa_density(h) for h in altitude])
    args = list(zip(run.t.tolist(), altitude.tolist(), density.tolist(), strict=True))
    applied = np.array([law(*a) for a in args], float)
    unclipped = np.array([raw(*a) for a in args], float)
    model_out = np.asarray(outputs(run.y.T[:N_STATES], applied.T, density, vehicle), float).T
    rates = np.array([rhs(t, y) for t, y in zip(run.t, run.y, strict=True)], float)
    gusts = gust_samples(disturbances, airspeed0, run.t, run.y)
    extra = np.column_stack([np.hypot(rates[:, X_E], rates[:, Y_E]), -rates[:, Z_E], gusts])
    return Columns(applied, saturation_fraction(unclipped, applied), density, np.hstack([model_out, extra]),
                   tuple(CONTROL_NAMES), names, units)


def run_metrics(states: np.ndarray, y0: np.ndarray, y_end: np.ndarray, t_end: float) -> dict[str, float]:
    """Whole-flight numbers: duration, final altitude and density, lateral excursion from the start."""
    every = np.vstack([y0[None, :], states.reshape(-1, 12), y_end[None, :]])
    horizontal = np.hypot(every[:, 9] - y0[9], every[:, 10] - y0[10])
    return {"duration": float(t_end), "altitude_start": float(-y0[11]), "altitude_end": float(-y_end[11]),
            "density_end": float(isa_density(-y_end[11])), "lateral_excursion": float(np.max(horizontal)),
            "distance_end": float(horizontal[-1]),
            "mean_airspeed": float(np.mean(every[:, 0])) if every.size else math.nan}
