"""Vehicle files that say two things, or a physically impossible value, are refused with the numbers (user trial)."""

from __future__ import annotations

import pytest

from airship_cli.errors import VehicleError
from airship_cli.model.vehicle import vehicle_from_text
from airship_cli.resources import vehicles_dir

SHIPPED = (vehicles_dir() / "stratospheric_gertler.yaml").read_text()
RHO_U = 0.0767 * 327160.0          # the shipped design density times the hull volume, kg


def _edited(old: str, new: str, text: str = SHIPPED) -> str:
    assert old in text
    return text.replace(old, new, 1)


def test_a_mass_that_is_not_rho_u_with_zero_heaviness_is_refused_with_the_implied_heaviness():
    text = _edited("mass_kg: 25093.172", "mass_kg: 25300.0")
    with pytest.raises(VehicleError) as exc:
        vehicle_from_text(text)
    implied = (25300.0 - RHO_U) * 9.81                          # 2028.7 N of weight over buoyancy
    assert exc.value.key == "mass.mass_kg" and exc.value.line == text.splitlines().index(
        next(x for x in text.splitlines() if "mass_kg: 25300.0" in x)) + 1
    message = str(exc.value)
    assert f"heaviness_N = mg − B = {implied:.5g} N" in message and "the file says 0 N" in message
    assert "25093.2 kg" in message and f"give heaviness_N: {implied:.5g}" in message


def test_a_mass_with_the_heaviness_it_implies_is_accepted_and_its_buoyancy_is_rho_u_g():
    implied = (25300.0 - RHO_U) * 9.81
    text = _edited("heaviness_N: 0.0", f"heaviness_N: {implied:.6f}", _edited("mass_kg: 25093.172", "mass_kg: 25300.0"))
    vehicle = vehicle_from_text(text)
    assert vehicle.params.buoyancy_N == pytest.approx(RHO_U * 9.81, rel=1e-12)


def test_a_mass_rounded_to_five_digits_is_still_neutrally_buoyant():
    vehicle_from_text(_edited("mass_kg: 25093.172", "mass_kg: 25093.0"))      # 0.17 kg: within 1e-4 of mg


def test_a_fin_efficiency_above_one_is_refused_at_its_own_key_without_a_calibration_block():
    text = _edited("efficiency: 0.552429", "efficiency: 7.0")
    text = text[: text.index("\ncalibration:")] + "\n"
    with pytest.raises(VehicleError) as exc:
        vehicle_from_text(text)
    assert exc.value.key == "aerodynamics.fins.efficiency" and "less than or equal to 1" in str(exc.value)


def test_a_value_outside_its_calibration_bounds_is_named_by_its_physical_key_and_line():
    text = _edited("efficiency: 0.552429", "efficiency: 0.1")
    with pytest.raises(VehicleError) as exc:
        vehicle_from_text(text)
    lines = text.splitlines()
    assert exc.value.key == "aerodynamics.fins.efficiency"
    assert "efficiency: 0.1" in lines[exc.value.line - 1]
    assert "0.1 is outside its calibration bounds [0.2, 1] (calibration: aerodynamics.fins.efficiency" in str(
        exc.value)
