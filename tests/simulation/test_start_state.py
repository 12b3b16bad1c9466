"""The initial state: inside the standard atmosphere (else an input error naming the key) and inside the
model's domain (else the flight fails at once, as a crossing of the domain's bounds would make it)."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from airship_cli.errors import ScenarioError
from airship_cli.resources import scenarios_dir
from tests.simulation.conftest import STABLE_LEVEL, fly, sim_text

HOLD = "- {name: hold, hold: {}, until: {time_s: 50}}\n"
DENSE_TRIM = "{scenario: ascend_helical.yaml, at: {parameter_kgpm3: 1.36}}"   # denser than at -900 m


def with_offset(offset: str, phases: str = HOLD) -> str:
    return sim_text(STABLE_LEVEL, phases).replace("phases:", f"  offset: {offset}\nphases:")


def test_a_trim_density_outside_the_atmosphere_is_an_input_error_naming_the_trim():
    with pytest.raises(ScenarioError) as info:
        fly(sim_text(DENSE_TRIM, HOLD))
    err = info.value
    assert err.key == "initial.trim" and err.line == 4 and err.source == "t.yaml"
    assert "density 1.36 kg/m^3 is outside the standard atmosphere" in err.message
    assert "initial.altitude_m" in err.message


def test_a_trim_density_outside_the_atmosphere_flies_at_a_given_altitude():
    _, run = fly(sim_text(DENSE_TRIM, HOLD).replace("phases:", "  altitude_m: 0\nphases:"))
    assert run.status == "ok"


def test_a_z_offset_above_the_atmosphere_is_an_input_error_naming_the_offset():
    with pytest.raises(ScenarioError) as info:
        fly(with_offset("{z_E_m: -70000}"))                # 21 km + 70 km
    err = info.value
    assert err.key == "initial.offset.z_E_m" and err.line == 5
    assert "outside the standard atmosphere" in err.message and "-900 m .. 85 km" in err.message


def test_a_start_outside_the_atmosphere_exits_2_without_a_traceback(tmp_path):
    from airship_cli.cli.app import _register_commands, app

    _register_commands()
    path = tmp_path / "z.yaml"
    path.write_text(with_offset("{z_E_km: -70}").replace("straight_level.yaml",
                                                           str(scenarios_dir() / "straight_level.yaml")))
    res = CliRunner().invoke(app, ["simulate", str(path), "-o", str(tmp_path / "z.h5")])
    assert res.exit_code == 2, res.output
    assert "key 'initial.offset.z_E_km'" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "z.h5").exists()


@pytest.mark.parametrize("offset, reason", [
    ("{alpha_deg: 85}", "|alpha| above 80 deg"),
    ("{theta_deg: -90}", "|theta| above 80 deg"),
    ("{V_mps: -14.5}", "airspeed below 0.5 m/s"),            # V = 0.2 m/s
])
def test_a_flight_starting_outside_the_model_domain_fails_at_the_start(offset, reason):
    _, run = fly(with_offset(offset, HOLD + "- {name: more, hold: {}, until: {time_s: 50}}\n"))
    phase = run.phases[0]
    assert run.status == "failed" and phase.status == "failed"
    assert phase.end_reason.startswith(f"failed: {reason}") and phase.end_reason.endswith("at the phase start")
    assert phase.t_end == 0.0 and run.metrics["duration"] == 0.0
    assert len(run.phases) == 1 and "not flown: more" in run.message
    assert run.time.tolist() == [0.0]                        # the start state is stored
