"""Re-run the paper comparison (docs/paper-reproduction.md) and fail when a result drifts.

A row that reference/reproduction.yaml records as met must stay met, and every value may move by at most
DRIFT × its tolerance (1e-3 relative for rows with zero tolerance). Regenerate with `make paper` after an
intended change of the model or the vehicle.
"""

from __future__ import annotations

import math

import pytest
import yaml

from airship_cli.calibration.paper import compare
from airship_cli.calibration.report import DRIFT, RECORD


def _check(rows, recorded):
    by_key = {(r["item"], r["quantity"]): r for r in recorded["rows"]}
    problems = []
    for row in rows:
        ref = by_key.get((row.item, row.quantity))
        if ref is None:
            problems.append(f"{row.item} {row.quantity}: not in {RECORD.name} (run make paper)")
            continue
        if ref["met"] and not row.met:
            problems.append(f"{row.item} {row.quantity}: was met, now {row.ours:g} vs paper {row.paper:g}")
        old = ref["ours"]
        if old is None or not math.isfinite(row.ours):
            if (old is None) != (not math.isfinite(row.ours)):
                problems.append(f"{row.item} {row.quantity}: {old} -> {row.ours}")
            continue
        allowed = DRIFT * row.tolerance if row.tolerance > 0 else 1e-3 * max(abs(old), 1e-6)
        if abs(row.ours - old) > allowed + 1e-9 * max(1.0, abs(old)):
            problems.append(f"{row.item} {row.quantity}: drifted {old:g} -> {row.ours:g} (allowed ±{allowed:g})")
    return problems


def test_paper_comparison_has_not_drifted():
    recorded = yaml.safe_load(RECORD.read_text(encoding="utf-8"))
    cmp = compare(simulate=False)
    problems = _check(cmp.rows, recorded)
    assert not problems, "\n".join(problems)


@pytest.mark.slow
def test_paper_simulations_have_not_drifted():
    recorded = yaml.safe_load(RECORD.read_text(encoding="utf-8"))
    cmp = compare(simulate=True)
    rows = [r for r in cmp.rows if r.item in ("simulated_turn_radius", "helical_climb_excursion")]
    assert not _check(rows, recorded)


def test_full_rudder_skid_is_the_standard_bifurcation_analysis_of_the_paper():
    # Sect. 4.2: "standard bifurcation analysis" = one surface continued, the others at the cruise trim.
    # Holding γ = φ = 0 with throttle and aileron freed (the first version) gave 10.8° instead.
    from airship_cli.calibration.paper import _authority
    from airship_cli.model import load_vehicle

    bank, skid = _authority(load_vehicle("stratospheric_gertler"))
    assert 27.0 <= skid <= 33.0           # paper: ±30° at full rudder
    assert 3.0 <= bank <= 6.0             # paper: about ±5° at full aileron
