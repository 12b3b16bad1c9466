"""A generic model that turns NaN ends its branch NON_FINITE (new-user trial 6: the Selkov model NaN for
b > 0.5 stopped as MIN_STEP, 'corrector failed at the minimum step', with no word of NaN)."""

from __future__ import annotations

import textwrap

import numpy as np

from airship_cli import api
from airship_cli.continuation import StopReason

MODEL = textwrap.dedent("""\
    import numpy as np

    def nan_later(x, p):
        a, b = p["a"], p["b"]
        v = np.array([-x[0] + a * x[1] + x[0] ** 2 * x[1], b - a * x[1] - x[0] ** 2 * x[1]])
        return v * (np.nan if b > 0.5 else 1.0)
    """)
SCENARIO = textwrap.dedent("""\
    name: nan_later
    model:
      function: badmodels.py:nan_later
      states: [x, y]
      parameters: {a: 0.08, b: 0.1}
    continuation:
      parameter: b
      start: 0.1
      range: [0.05, 1.5]
      direction: up
      step: {initial: 0.01, min: 1.0e-7, max: 0.02}
      max_points: 400
    start:
      states: {x: 0.1, y: 0.5555555555555556}
    """)


def test_a_model_nan_beyond_b_half_stops_non_finite_with_the_points_before(tmp_path):
    (tmp_path / "badmodels.py").write_text(MODEL)
    (tmp_path / "s.yaml").write_text(SCENARIO)
    branch = api.run_continuation(api.load_scenario(tmp_path / "s.yaml")).branches["main"]
    assert branch.stop_reason == StopReason.NON_FINITE.name
    assert 0.4999 < branch.parameter[-1] <= 0.5 and np.isfinite(branch.states).all()
    assert "non-finite values (NaN or inf) beyond b = 0.49999" in branch.message
    # the equilibria before it are Selkov's: x = b, y = b / (a + b²)
    b = branch.parameter
    assert np.allclose(branch.states[:, 0], b, atol=1e-9) and np.allclose(branch.states[:, 1], b / (0.08 + b * b),
                                                                          atol=1e-9)
