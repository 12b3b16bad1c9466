"""Vehicle-file checks from the last user trial (issue 15): a fin tip chord above its root chord is a reverse
taper, accepted with the trapezoid's geometry; a heaviness given with only the design density makes the
airship that much heavier than the air it displaces there (B = ρ·U·g, as the design density says when both
mass keys are given), instead of silently lowering the buoyancy."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import quad

from airship_cli.errors import VehicleError
from airship_cli.model.vehicle import vehicle_from_text
from airship_cli.resources import vehicles_dir

SHIPPED = (vehicles_dir() / "stratospheric_gertler.yaml").read_text()
U, RHO, G = 327160.0, 0.0767, 9.81
SPAN, ROOT, TE = 28.0, 34.0, 222.0


def _edited(text: str, *pairs: tuple[str, str]) -> str:
    for old, new in pairs:
        assert old in text
        text = text.replace(old, new, 1)
    return text


def _aerodynamic_centre(root: float, tip: float) -> float:
    """The fin's aerodynamic centre station: the chord-weighted mean of the quarter-chord line of the trapezoid
    with a straight trailing edge at TE (independent of the tool's MAC formulas), by quadrature."""
    def chord(y):
        return root + (tip - root) * y / SPAN

    area = quad(chord, 0.0, SPAN)[0]
    return quad(lambda y: (TE - chord(y) + 0.25 * chord(y)) * chord(y), 0.0, SPAN)[0] / area


@pytest.mark.parametrize("tip", [17.0, 34.0, 51.0])   # taper 0.5 (shipped), 1, 1.5 (reverse)
def test_a_reverse_taper_fin_is_accepted_and_its_aerodynamic_centre_is_the_trapezoids(tip):
    vehicle = vehicle_from_text(_edited(SHIPPED, ("tip_chord_m: 17.0", f"tip_chord_m: {tip}")))
    derived = vehicle.derived
    assert derived["aerodynamics.fins.area_each_m2"] == pytest.approx(0.5 * (ROOT + tip) * SPAN, rel=1e-14)
    x_ac = derived["aerodynamics.fins.arm_m"] + derived["hull.cv_from_nose_m"]
    assert x_ac == pytest.approx(_aerodynamic_centre(ROOT, tip), rel=1e-12)


def test_a_fin_tip_reaching_ahead_of_the_nose_is_refused_naming_the_key():
    text = _edited(SHIPPED, ("tip_chord_m: 17.0", "tip_chord_m: 230.0"))
    with pytest.raises(VehicleError) as exc:
        vehicle_from_text(text)
    assert exc.value.key == "aerodynamics.fins.tip_chord_m"
    assert "expected tip_chord_m < trailing_edge_from_nose_m = 222 m" in str(exc.value)


def test_heaviness_with_only_the_design_density_is_mass_over_the_design_buoyancy():
    """500 N heavy, design density only: B = ρ·U·g and m = ρ·U + 500/g, the same airship as the file that gives
    both mass keys with that mass (which the buoyancy check accepts); it was m = ρ·U, B = ρ·U·g − 500 N."""
    only_density = _edited(SHIPPED, ("  mass_kg: 25093.172", "  # no mass_kg"),
                           ("heaviness_N: 0.0", "heaviness_N: 500.0"))
    vehicle = vehicle_from_text(only_density)
    assert vehicle.params.buoyancy_N == pytest.approx(RHO * U * G, rel=1e-14)
    assert vehicle.params.mass_kg == pytest.approx(RHO * U + 500.0 / G, rel=1e-14)
    both = _edited(SHIPPED, ("mass_kg: 25093.172", f"mass_kg: {RHO * U + 500.0 / G!r}"),
                   ("heaviness_N: 0.0", "heaviness_N: 500.0"))
    twin = vehicle_from_text(both)
    for name, value in vars(twin.params).items():
        assert np.isclose(float(getattr(vehicle.params, name)), float(value), rtol=1e-13, atol=0.0), name


def test_a_heaviness_that_leaves_no_mass_is_refused_with_exit_code_2(tmp_path):
    path = tmp_path / "light.yaml"
    path.write_text(_edited(SHIPPED, ("  mass_kg: 25093.172", "  # no mass_kg"),
                            ("heaviness_N: 0.0", "heaviness_N: -300000.0")))
    scenario = tmp_path / "s.yaml"
    scenario.write_text(f"""name: light
vehicle: {path}
condition: {{density_kgpm3: 0.075, controls: {{tilt_deg: 0.0}}}}
continuation: {{parameter: elevator_deg, start: 1.0, range: [-2.0, 25.0]}}
constraints: {{gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}}
free: [throttle, rudder, aileron]
""")
    run = subprocess.run([sys.executable, "-m", "airship_cli", "validate", str(scenario)], capture_output=True,
                         text=True, check=False)
    assert run.returncode == 2
    assert "light.yaml" in run.stderr and "mass.heaviness_N" in run.stderr and "Traceback" not in run.stderr
    assert "mass_kg = ρ·U + heaviness_N/g must be positive" in run.stderr
