""""Not computed" is what lies beyond where the branch stopped, not beyond where it turned: a cell the branch's
line meets only past a fold of the branch (its lowest point inside its rows) was computed past: the branch
turned back there, so the cell stays "undecided" (issue 15, last trial's not-computed cells)."""

from __future__ import annotations

import numpy as np

from airship_cli.plotting.envelope_region import stable_feasible_region
from tests.plotting.test_envelope_cells import Branch, Line, Located


def _region(parameter: np.ndarray, folds=()):
    fold = Line("lp", "LP", 0.3, 0.0, (0.0, 1.0))
    sat = Line("s", "SAT-throttle_max", 0.1, 0.0, (0.0, 1.0))
    ok = np.ones(parameter.size, dtype=bool)
    return stable_feasible_region([fold, sat], Branch(parameter, ok, ok, folds), 0.5)


def test_the_cell_past_a_fold_of_the_branch_is_undecided_not_computed():
    """The branch comes down to the fold line p1 = 0.3 and goes back up (S past a fold): below the fold
    there is no trim of it, but it did not stop there. Between the fold and the saturation line p1 = 0.1:
    undecided."""
    down, up = np.linspace(1.0, 0.3, 30), np.linspace(0.3, 1.0, 30)[1:]
    region = _region(np.concatenate([down, up]), (Located(28),))
    assert any(np.isfinite(lo).any() for lo, _ in region.undecided)
    assert not any(np.isfinite(lo).any() for lo, _ in region.not_computed)
    assert region.beyond == ()


def test_the_cell_past_where_the_branch_stopped_is_not_computed():
    """The same branch stopped on its way down at p1 = 0.3 (its last row): the cell below is not computed."""
    region = _region(np.linspace(1.0, 0.3, 30), (Located(28),))
    assert any(np.isfinite(lo).any() for lo, _ in region.not_computed)
    assert region.beyond == ("branch:",)
