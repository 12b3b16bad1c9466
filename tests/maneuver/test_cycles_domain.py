"""The open-loop equilibria drawn with an airship's cycles end at the edge of the model's domain, as the
trim branches do (issue 15, new-user trial: at ρ = 0.22 they ran from θ = 27° through a fold at θ = −90°
to θ = −207°, roots that are no flight, and squashed the θ panel of the cycles figure)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli import api
from airship_cli.continuation.periodic import CycleSettings
from airship_cli.maneuver.cycles import equilibria_through, find_hopf
from airship_cli.maneuver.problem import build_problem
from airship_cli.model import equations as eq
from airship_cli.model.domain import TRIM_ANGLE_LIMIT

SCENARIO = """\
name: sl_cyc_rho22
vehicle: stratospheric_gertler
condition:
  density_kgpm3: 0.22
  controls: {tilt_deg: 0.0}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0}
continuation:
  parameter: elevator_deg
  start: 1.3
  range: [-2.0, 25.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}
  max_points: 400
constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
"""
THETA = 7


@pytest.fixture(scope="module")
def equilibria():
    scenario = api.scenario_from_text(SCENARIO, source="sl_cyc_rho22.yaml")
    mp = build_problem(scenario)
    _, hopf = find_hopf(api.run_continuation(scenario), "H1")
    st = CycleSettings(parameter_min=math.radians(-2.0), parameter_max=math.radians(25.0))  # the scenario's range
    return mp, hopf, equilibria_through(mp, hopf.controls, np.asarray(hopf.states, dtype=float), hopf.parameter, st)


def test_cycle_equilibria_end_at_the_model_domain_edge(equilibria):
    mp, hopf, eqb = equilibria
    theta = eqb.states[:, THETA]
    assert np.all(np.abs(theta) <= TRIM_ANGLE_LIMIT + 1e-9)
    assert math.degrees(theta.min()) == pytest.approx(-90.0, abs=1e-6)   # located on the edge, where it stops
    assert math.degrees(theta.max()) == pytest.approx(27.0483, abs=1e-3)  # the other end: the elevator range
    # still the open-loop equilibria through the Hopf trim: f(x, u) = 0 at the Hopf controls, δe the parameter
    layout = mp.layout
    X = np.empty((eq.N_INPUTS, len(eqb.parameter)))
    X[:layout.n_states] = eqb.states.T
    X[layout.n_states:layout.n_states + eq.N_CONTROLS] = np.asarray(hopf.controls, dtype=float)[:, None]
    X[layout.n_states + layout.parameter_index] = eqb.parameter
    X[-1] = layout.density
    out = np.empty((layout.n_states, X.shape[1]))
    eq.derivative_columns(eq.pack(layout.vehicle.params), X, out)
    assert np.max(np.abs(out)) < 1e-8
    assert np.min(np.abs(eqb.parameter - hopf.parameter)) < 1e-12
