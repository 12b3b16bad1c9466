"""How `airship continue` prints a normal-form coefficient with its estimated error: the value
while the error is at most half of it, "sign only" while it is below the value, "undetermined"
once the error bar contains 0; exact (error 0) and older files (no error) as before."""

from __future__ import annotations

import math

import pytest

from airship_cli.cli.curves_display import coefficient_text, coefficient_texts


@pytest.mark.parametrize(("value", "error", "expected"), [
    (-4.0, None, "l2 = -4"),
    (-4.0, 0.0, "l2 = -4"),
    (-4.0, 2e-9, "l2 = -4 (error 2e-09)"),
    (-4.0, 2.0, "l2 = -4 (error 2)"),
    (300.0, 200.0, "l2 ≈ 3e+02 (error 2e+02: sign only)"),
    (-204.6, 245.7, "l2 undetermined (-2e+02, error 2e+02)"),
    (239.7, 5604.0, "l2 undetermined (2e+02, error 6e+03)"),
    (1.0, math.inf, "l2 undetermined (1, error inf)"),
])
def test_coefficient_is_printed_as_far_as_its_error_allows(value, error, expected):
    assert coefficient_text("l2", value, error) == expected


def test_error_columns_are_not_printed_as_coefficients_of_their_own():
    texts = coefficient_texts({"l2": 300.0, "l2_error": 200.0, "omega": 0.047})
    assert texts == ["l2 ≈ 3e+02 (error 2e+02: sign only)", "ω = 0.047 rad/s"]   # a frequency with its unit
