"""airship calibrate: targets-file validation, a synthetic fit with known constants, the output file."""

from __future__ import annotations

import textwrap

import pytest
import yaml
from typer.testing import CliRunner

from airship_cli.calibration import calibrate, evaluate, fitted_vehicle_text, targets_from_text
from airship_cli.calibration.solve import TargetSolver
from airship_cli.cli.app import _register_commands, app
from airship_cli.errors import InputError
from airship_cli.model import load_vehicle, vehicle_from_text
from airship_cli.resources import REPO_DIR

SCEN = REPO_DIR / "scenarios"
_register_commands()


def run_cli(args):
    res = CliRunner().invoke(app, args)
    return res.exit_code, res.output


def _targets(values: dict[str, dict]) -> str:
    return yaml.safe_dump({"name": "synthetic", "fit": {"propulsion.max_power_W": {},
                                                        "aerodynamics.elevator_effectiveness": {}},
                           "targets": [
        {"name": "cruise", "kind": "trim", "scenario": str(SCEN / "straight_level.yaml"),
         "at": {"elevator_deg": 1.3145}, "match": values["cruise"]},
        {"name": "climb", "kind": "trim", "scenario": str(SCEN / "ascend_min_time.yaml"),
         "at": {"density_kgpm3": 0.1557}, "match": values["climb"]}]})


def test_synthetic_fit_recovers_known_constants():
    truth = load_vehicle("stratospheric_gertler")
    # measure the true vehicle's trims, then fit a perturbed copy back to them
    probe = targets_from_text(_targets({"cruise": {"V_mps": {"value": 0, "sigma": 1}},
                                        "climb": {"V_mps": {"value": 0, "sigma": 1}}}), "probe", REPO_DIR)
    solver = TargetSolver()
    cruise = solver.trim(probe.targets[0], truth)
    climb = solver.trim(probe.targets[1], truth)
    measured = {
        "cruise": {"V_mps": {"value": cruise.value("V"), "sigma": 0.01},
                   "throttle": {"value": cruise.value("throttle"), "sigma": 0.001}},
        "climb": {"V_mps": {"value": climb.value("V"), "sigma": 0.01},
                  "elevator_deg": {"value": climb.value("elevator") * 57.29577951308232, "sigma": 0.05}},
    }
    targets = targets_from_text(_targets(measured), "synthetic", REPO_DIR)
    start = truth.with_values({"propulsion.max_power_W": 80000.0, "aerodynamics.elevator_effectiveness": 0.3})
    result = calibrate(start, targets, max_evaluations=60)
    got = {k.key: k for k in result.keys}
    assert got["propulsion.max_power_W"].after == pytest.approx(truth.value("propulsion.max_power_W"), rel=2e-3)
    assert got["aerodynamics.elevator_effectiveness"].after == pytest.approx(
        truth.value("aerodynamics.elevator_effectiveness"), rel=2e-2)
    assert result.after.chi2 < 1e-2 < result.before.chi2
    for k in result.keys:   # the uncertainty covers the truth
        assert abs(k.after - truth.value(k.key)) <= 3 * k.sigma + 1e-9 * abs(k.after)


def test_fitted_vehicle_text_keeps_comments_and_loads():
    v = load_vehicle("stratospheric_gertler")
    text = fitted_vehicle_text(v, {"mass.pendulum_arm_m": 10.0, "aerodynamics.fins.cant_deg": 50.0},
                               {"mass.pendulum_arm_m": 0.5}, label="calibrate test")
    again = vehicle_from_text(text)
    assert again.value("mass.pendulum_arm_m") == 10.0 and again.value("aerodynamics.fins.cant_deg") == 50.0
    assert "FITTED (calibrate test, ±0.5)" in text
    assert text.count("\n") == v.source_text.count("\n")
    assert "# case study" in text     # other comments untouched


def test_fitted_vehicle_text_keeps_the_line_break_of_a_key_without_comment():
    text = "name: t\nmass:\n  mass_kg: 1.0\n  gravity_mps2: 9.81\n"

    class Doc:
        lines = {("mass", "mass_kg"): 3}

    class Fake:
        _doc, source, source_text = Doc(), "t.yaml", text

    out = fitted_vehicle_text(Fake(), {"mass.mass_kg": 2.5}, {"mass.mass_kg": 0.1}, label="t")
    assert out.splitlines()[2] == "  mass_kg: 2.5  # FITTED (t, ±0.1)"
    assert out.splitlines()[3] == "  gravity_mps2: 9.81"


def test_calibration_targets_agree_with_paper_yaml():
    paper = yaml.safe_load((REPO_DIR / "reference" / "paper.yaml").read_text())
    cal = yaml.safe_load((REPO_DIR / "reference" / "calibration.yaml").read_text())
    trims = {"level_cruise": "level_cruise", "turn_tight": "turn_tight", "climb_trim": "climb_hopf",
             "climb_hopf": "climb_hopf"}
    for t in cal["targets"]:
        ref = paper["trims"][trims[t["name"]]]
        assert ref["role"] == "calibration"
        assert t["at"] == ref["at"]
        for key, m in t.get("match", {}).items():
            assert m["value"] == {**ref["states"], **ref["controls"]}[key]


def test_check_mode_evaluates_the_shipped_targets():
    targets = targets_from_text((REPO_DIR / "reference" / "calibration.yaml").read_text(),
                                str(REPO_DIR / "reference" / "calibration.yaml"), REPO_DIR / "reference")
    ev = evaluate(load_vehicle("stratospheric_gertler"), targets)
    assert ev.hopf["climb_hopf"] == pytest.approx(0.1557, abs=0.01)


BAD = [
    ("name: x\ntargets: []\n", "targets"),
    ("name: x\ntargets:\n  - name: a\n    kind: hopf\n    scenario: {scen}\n    at: {{density_kgpm3: 0.15}}\n"
     "    search: [0.1, 0.3]\n", "sigma"),
    ("name: x\ntargets:\n  - name: a\n    kind: trim\n    scenario: {scen}\n    at: {{density_kgpm3: 0.15}}\n"
     "    match: {{speed_mps: {{value: 1, sigma: 1}}}}\n", "match.speed_mps"),
    ("name: x\ntargets:\n  - name: a\n    kind: trim\n    scenario: {scen}\n    at: {{elevator_deg: 1}}\n"
     "    match: {{V_mps: {{value: 1, sigma: 1}}}}\n", "at.elevator_deg"),
    ("name: x\ntargets:\n  - name: a\n    kind: trim\n    scenario: nowhere.yaml\n    at: {{elevator_deg: 1}}\n"
     "    stable: true\n", "scenario"),
    ("name: x\nbogus: 1\ntargets:\n  - name: a\n    kind: trim\n    scenario: {scen}\n"
     "    at: {{x: 1}}\n    stable: true\n", "bogus"),
]


@pytest.mark.parametrize("text, key", BAD)
def test_bad_targets_file_exits_2_naming_the_key(tmp_path, capsys, text, key):
    path = tmp_path / "targets.yaml"
    path.write_text(textwrap.dedent(text.format(scen=SCEN / "ascend_min_time.yaml")))
    code, err = run_cli(["calibrate", str(path), "--vehicle", "stratospheric_gertler", "--check"])
    assert code == 2, err
    assert str(path) in err and key.split(".")[0] in err


def test_cli_fit_writes_the_vehicle(tmp_path, capsys):
    path = tmp_path / "t.yaml"
    path.write_text(yaml.safe_dump({"name": "one", "fit": {"propulsion.max_power_W": {}}, "targets": [
        {"name": "climb", "kind": "trim", "scenario": str(SCEN / "ascend_min_time.yaml"),
         "at": {"density_kgpm3": 0.1557}, "match": {"V_mps": {"value": 16.0, "sigma": 0.1}}}]}))
    out = tmp_path / "new.yaml"
    code, text = run_cli(["calibrate", str(path), "--vehicle", "stratospheric_gertler", "-o", str(out),
                          "--max-evaluations", "20"])
    assert code == 0, text
    assert "propulsion.max_power_W" in text and "residual" in text
    fitted = load_vehicle(out)
    assert fitted.value("propulsion.max_power_W") < 68100.0        # slower climb needs less power
    assert run_cli(["calibrate", str(path), "--vehicle", "stratospheric_gertler", "-o", str(out)])[0] == 2


def test_a_prior_fixes_a_key_the_targets_do_not_determine():
    # symmetric-flight targets carry no information on the rudder: the fit returns the prior with its σ
    truth = load_vehicle("stratospheric_gertler")
    probe = targets_from_text(_targets({"cruise": {"V_mps": {"value": 0, "sigma": 1}},
                                        "climb": {"V_mps": {"value": 0, "sigma": 1}}}), "probe", REPO_DIR)
    solver = TargetSolver()
    climb = solver.trim(probe.targets[1], truth)
    doc = yaml.safe_load(_targets({"cruise": {"V_mps": {"value": 0, "sigma": 1}},
                                   "climb": {"V_mps": {"value": climb.value("V"), "sigma": 0.01}}}))
    doc["targets"] = doc["targets"][1:]
    doc["fit"] = {"propulsion.max_power_W": {},
                  "aerodynamics.rudder_effectiveness": {"prior": {"value": 0.4, "sigma": 0.05}}}
    targets = targets_from_text(yaml.safe_dump(doc), "prior", REPO_DIR)
    assert targets.priors == {"aerodynamics.rudder_effectiveness": (0.4, 0.05)}
    start = truth.with_values({"propulsion.max_power_W": 80000.0})
    result = calibrate(start, targets, max_evaluations=40)
    got = {k.key: k for k in result.keys}
    rudder = got["aerodynamics.rudder_effectiveness"]
    assert rudder.after == pytest.approx(0.4, abs=1e-4)
    assert rudder.sigma == pytest.approx(0.05, rel=1e-2)
    assert got["propulsion.max_power_W"].after == pytest.approx(truth.value("propulsion.max_power_W"), rel=2e-3)
    assert [r.target for r in result.after.rows].count("prior") == 1


def test_a_prior_outside_the_bounds_is_invalid_input():
    text = _targets({"cruise": {"V_mps": {"value": 14.0, "sigma": 1}}, "climb": {"V_mps": {"value": 16, "sigma": 1}}})
    doc = yaml.safe_load(text)
    doc["fit"]["propulsion.max_power_W"] = {"min": 4e4, "max": 1e5, "prior": {"value": 2e5, "sigma": 1e4}}
    with pytest.raises(InputError) as err:
        targets_from_text(yaml.safe_dump(doc), "t.yaml", REPO_DIR)
    assert err.value.key == "fit.propulsion.max_power_W.prior.value"


def test_the_shipped_vehicle_is_the_optimum_of_its_calibration_file():
    # vehicles/stratospheric_gertler.yaml = the output of `airship calibrate reference/calibration.yaml`:
    # a restart from it must stay there (each key within 1e-3 of its bounds' width)
    from airship_cli.calibration import load_targets

    vehicle = load_vehicle("stratospheric_gertler")
    targets = load_targets(REPO_DIR / "reference" / "calibration.yaml")
    result = calibrate(vehicle, targets, max_evaluations=60)
    for k in result.keys:
        assert abs(k.after - k.before) <= 1e-3 * (k.upper - k.lower), k.key
    assert result.after.chi2 == pytest.approx(result.before.chi2, rel=1e-3)


def test_the_covariance_scales_the_target_rows_only():
    import numpy as np

    from airship_cli.calibration.fit import _covariance

    rng = np.random.default_rng(1)
    jt, r = rng.normal(size=(6, 2)), rng.normal(size=6)
    free = np.array([True, True])
    s2 = float(r @ r) / (6 - 2)
    plain = _covariance(jt, np.zeros((0, 2)), r, free)
    np.testing.assert_allclose(plain, s2 * np.linalg.inv(jt.T @ jt), rtol=1e-10)
    wide = _covariance(jt, np.array([[1e-8, 0.0]]), r, free)       # a prior of σ = 1e8 on key 0
    np.testing.assert_allclose(wide, plain, rtol=1e-6)
    tight = _covariance(jt, np.array([[1e4, 0.0]]), r, free)       # a prior of σ = 1e-4 on key 0
    assert np.sqrt(tight[0, 0]) == pytest.approx(1e-4, rel=1e-3)


def test_check_with_a_prior_on_a_key_the_vehicle_lacks_is_exit_2(tmp_path):
    doc = yaml.safe_load(_targets({"cruise": {"V_mps": {"value": 14.7, "sigma": 0.1}},
                                   "climb": {"V_mps": {"value": 16.6, "sigma": 0.1}}}))
    doc["fit"] = {"aerodynamics.no_such_key": {"min": 0.0, "max": 1.0, "prior": {"value": 0.5, "sigma": 0.1}}}
    path = tmp_path / "t.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, out = run_cli(["calibrate", str(path), "--vehicle", "stratospheric_gertler", "--check"])
    assert code == 2 and "aerodynamics.no_such_key" in out and "Traceback" not in out


def test_a_prior_outside_the_vehicles_own_bounds_is_invalid_input():
    from airship_cli.calibration.fit import resolve_bounds

    doc = yaml.safe_load(_targets({"cruise": {"V_mps": {"value": 14.7, "sigma": 0.1}},
                                   "climb": {"V_mps": {"value": 16.6, "sigma": 0.1}}}))
    doc["fit"] = {"mass.pendulum_arm_m": {"prior": {"value": 40.0, "sigma": 1.0}}}   # vehicle: [1.57, 18]
    targets = targets_from_text(yaml.safe_dump(doc), "t.yaml", REPO_DIR)
    with pytest.raises(InputError) as err:
        resolve_bounds(load_vehicle("stratospheric_gertler"), targets)
    assert err.value.key == "fit.mass.pendulum_arm_m.prior.value" and "18" in err.value.message


@pytest.mark.parametrize("value, written", [(1e6, "1.0e+06"), (2.0, "2.0"), (0.000123456789, "0.000123457"),
                                            (-3e-7, "-3.0e-07"), (72281.1, "72281.1")])
def test_fitted_values_are_written_so_that_yaml_reads_a_float(value, written):
    from airship_cli.calibration.output import _format

    assert _format(value) == written and yaml.safe_load(f"k: {written}")["k"] == pytest.approx(value, rel=5e-6)


def test_a_crlf_line_with_a_comment_keeps_its_line_ending():
    text = "name: t\r\nmass:\r\n  mass_kg: 1.0  # note\r\n  gravity_mps2: 9.81\r\n"

    class Doc:
        lines = {("mass", "mass_kg"): 3}

    class Fake:
        _doc, source, source_text = Doc(), "t.yaml", text

    out = fitted_vehicle_text(Fake(), {"mass.mass_kg": 2.5}, None, label="t")
    assert out.split("\r\n")[2] == "  mass_kg: 2.5  # FITTED (t); note" and out.count("\r\n") == 4
