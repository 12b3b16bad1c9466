"""The engine's refusal of a start outside the parameter bounds writes values as people read them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.continuation import ContinuationSettings, Problem, continue_branch
from airship_cli.units import DisplayText


def _line(parameter_text=None) -> Problem:
    return Problem(residual=lambda u, lam: np.array([u[0] - lam]), n_unknowns=1, parameter_name="beta",
                   parameter_text=parameter_text)


def test_a_start_outside_the_bounds_is_named_in_degrees_when_the_parameter_is_an_angle():
    # regression (user trial): "the start beta_target = -0.436332 is outside [-0.0872665, 0.0872665]"
    settings = ContinuationSettings(parameter_min=math.radians(-5.0), parameter_max=math.radians(5.0))
    with pytest.raises(ValueError, match=r"the start beta = -25 deg is outside \[-5 deg, 5 deg\]"):
        continue_branch(_line(DisplayText("rad")), [math.radians(-25.0)], math.radians(-25.0), settings)
    with pytest.raises(ValueError, match=r"the start beta = 2 is outside \[-1, 1\]"):   # no unit: "%g"
        continue_branch(_line(), [2.0], 2.0, ContinuationSettings(parameter_min=-1.0, parameter_max=1.0))
