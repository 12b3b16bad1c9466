"""A branch of cycles "from H1" is the family born at that Hopf point: the first cycle's size must be the
normal form's prediction, else the offset is halved (the corrector can fall onto another family: the
equilibrium itself past a fold of cycles, or the large stable cycles beyond it, as in the CSTR of the
new-user trial, issue 15)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from airship_cli.continuation.periodic import CycleProblem, CycleSettings, continue_from_hopf
from airship_cli.continuation.periodic.start import AMPLITUDE_TOL, start_at_hopf
from airship_cli.errors import ConvergenceError
from tests.continuation.test_periodic_bifurcations import bautin


def _small_radius(beta1: float) -> float:
    """The small (unstable) cycle of the Bautin form with β₂ = 1: r² = (1 − √(1 + 4β₁))/2."""
    return math.sqrt(0.5 * (1.0 - math.sqrt(1.0 + 4.0 * beta1)))


def test_a_start_past_the_fold_of_cycles_halves_the_offset_onto_the_small_family():
    """Offset 0.3 lies past the fold of cycles at β₁ = −1/4, where no cycle exists: the corrector used to
    converge to the equilibrium (a cycle of size 0) and call it the branch. Now 0.3 and 0.3/2 ... are
    refused until the size agrees (0.15: 11 % over the prediction), and the branch is the small family."""
    st = CycleSettings(ntst=20, ncol=4, max_points=40, initial_step=0.02, max_step=0.05, parameter_max=0.2)
    br = continue_from_hopf(bautin(1.0), np.zeros(2), 0.0, 1.0, settings=st, offset=0.3)
    assert br.parameter[0] == pytest.approx(-0.15, abs=1e-12)
    radius = np.hypot(br.profiles[0, :, 0], br.profiles[0, :, 1])
    np.testing.assert_allclose(radius, _small_radius(-0.15), atol=1e-7)
    assert br.n_unstable[0] == 1  # the small cycles are unstable
    (lpc,) = br.special("LPC")
    assert lpc.parameter == pytest.approx(-0.25, abs=1e-8)


def test_a_start_that_finds_no_cycle_of_the_predicted_size_says_to_try_a_smaller_offset():
    st = CycleSettings(ntst=20, ncol=4)
    with pytest.raises(ConvergenceError, match=r"refused .*try a smaller 'offset'"):
        start_at_hopf(bautin(1.0), np.zeros(2), 0.0, 1.0, None, st, 0.3 * 2.0 ** 12)  # 12 halvings end at 0.6


B, BETA = 9.7, 2.0  # the CSTR of the trial: subcritical Hopf near its generalized Hopf point


def cstr() -> CycleProblem:
    def field(x, d):
        r = d * (1.0 - x[0]) * np.exp(x[1])
        return np.stack([-x[0] + r, -x[1] + B * r - BETA * x[1]])

    return CycleProblem(field=field, n_states=2, state_names=("x1", "x2"), parameter_name="D")


def cstr_hopf() -> tuple[np.ndarray, float, float]:
    """(x, D, ω) of the Hopf point, independently: on the equilibria x1 = (1 + β)x2/B, D = x1 e^(−x2)/(1 − x1),
    the trace of the Jacobian −2 − β − D e^(x2) + B x1 vanishes; ω² is its determinant there."""
    def equilibrium(x2):
        x1 = (1.0 + BETA) * x2 / B
        return x1, x1 * math.exp(-x2) / (1.0 - x1)

    def jacobian(x2):
        x1, d = equilibrium(x2)
        e = d * math.exp(x2)
        return np.array([[-1.0 - e, x1], [-B * e, -1.0 - BETA + B * x1]])

    x2 = brentq(lambda s: np.trace(jacobian(s)), 1.5, 2.0, xtol=1e-15)  # the first of two
    x1, d = equilibrium(x2)
    return np.array([x1, x2]), d, math.sqrt(np.linalg.det(jacobian(x2)))


@pytest.fixture(scope="module")
def cstr_branches():
    x0, d0, omega = cstr_hopf()
    st = CycleSettings(ntst=40, ncol=4, max_points=25, initial_step=1e-3, min_step=1e-8, max_step=0.05)
    return d0, {off: continue_from_hopf(cstr(), x0, d0, omega, settings=st, offset=off) for off in (1e-4, 1e-6)}


def test_cstr_cycles_from_h1_are_the_small_unstable_family_with_its_fold_whatever_the_offset(cstr_branches):
    """At offset 1e-4 the run used to start on the large stable cycles beyond the fold of cycles (x2 ±0.40,
    "60 stable, no LPC"); the family born at H1 is unstable and folds at D ≈ 0.2027489 (as from 1e-6)."""
    d0, branches = cstr_branches
    assert d0 == pytest.approx(0.2028022, abs=1e-7)
    folds = {}
    for off, br in branches.items():
        assert br.n_unstable[0] == 1, off          # the subcritical family
        assert d0 - off <= br.parameter[0] < d0    # at the offset or closer, on the stable side of the trims
        (lpc,) = br.special("LPC")
        folds[off] = lpc.parameter
    assert folds[1e-4] == pytest.approx(0.2027489, abs=1e-7)
    assert folds[1e-4] == pytest.approx(folds[1e-6], abs=1e-9)
    assert 0.0 < AMPLITUDE_TOL < 0.5
