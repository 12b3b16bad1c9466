"""The run's events tested together (detectors.EventSet, issue 14): one array operation for the events on
unknowns, one comparison of all signs, and the same branch and special points as the events one by one."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.continuation import ContinuationSettings, continue_branch
from airship_cli.continuation import examples as ex
from airship_cli.continuation.detectors import BUILTIN_DETECTORS, Event, EventSet, event_detectors


def _lorenz_events():
    """Bounds on x and z of the Lorenz branch (x = z = ... crossed on the way to ρ = 30), on unknowns,
    and one event given by a function (ρ itself), in a mixed order."""
    return (Event("x_max", kind="SAT", value=3.0, unknown=0),
            Event("rho_20", lambda u, lam: lam, kind="USER", value=20.0),
            Event("z_min", kind="SAT", value=-1.0, unknown=2),
            Event("z_max", kind="SAT", value=12.5, unknown=2))


def _branch(**changes):
    problem, u0, rho0 = ex.lorenz(rho0=2.0)
    settings = ContinuationSettings(initial_step=0.38, max_step=0.38, max_points=120, parameter_max=30.0,
                                    **changes)
    return continue_branch(problem, u0, rho0, settings)


def test_events_tested_together_give_the_branch_of_the_events_one_by_one():
    events = _lorenz_events()
    together = _branch(events=events)
    one_by_one = _branch(detectors=(*BUILTIN_DETECTORS, *events))   # each event its own detector
    np.testing.assert_array_equal(together.unknowns, one_by_one.unknowns)
    np.testing.assert_array_equal(together.parameter, one_by_one.parameter)
    got = [(s.kind, s.name, s.parameter, s.index) for s in together.special_points]
    assert got == [(s.kind, s.name, s.parameter, s.index) for s in one_by_one.special_points]
    names = {s.name: s for s in together.special_points}
    # x = √(β(ρ−1)) = 3 at ρ = 1 + 9/β, z = ρ − 1 = 12.5 at ρ = 13.5, and ρ = 20 itself
    assert names["x_max"].parameter == pytest.approx(1.0 + 9.0 / ex.LORENZ_BETA, abs=1e-9)
    assert names["z_max"].parameter == pytest.approx(13.5, abs=1e-9)
    assert names["rho_20"].parameter == pytest.approx(20.0, abs=1e-9)
    assert "z_min" not in names   # z = ρ − 1 > 0 on the whole branch: never crossed


def test_a_run_with_plain_events_tests_them_as_one_detector():
    events = _lorenz_events()
    (detector,) = event_detectors(events, 3)
    assert isinstance(detector, EventSet) and detector.events == events


class _Shifted(Event):
    """A subclass may change the test: it stays a detector of its own."""


def test_an_event_subclass_stays_its_own_detector():
    events = (*_lorenz_events(), _Shifted("s", kind="USER", unknown=1))
    assert event_detectors(events, 3) == events


def test_event_set_values_and_candidates_are_those_of_the_events():
    events = _lorenz_events()
    detector = EventSet(events)

    class Rec:   # what evaluate reads of a point record
        def __init__(self, X):
            self.X = np.asarray(X, dtype=float)

    a, b = Rec([2.0, 2.0, 11.0, 12.0]), Rec([3.5, 3.5, 13.0, 21.0])
    va, vb = detector.evaluate(a, None), detector.evaluate(b, None)
    for values, rec in ((va[0], a), (vb[0], b)):
        assert values.tolist() == [e.evaluate(rec, None) for e in events]
    found = detector.candidates(a, b, va, vb, None)
    assert [c.name for c in found] == ["x_max", "rho_20", "z_max"]
    assert [(c.tau_a, c.tau_b) for c in found] == [(-1.0, 0.5), (-8.0, 1.0), (-1.5, 0.5)]
    assert all(c.detector is events[k] for c, k in zip(found, (0, 1, 3), strict=True))
    assert detector.candidates(a, a, va, va, None) == []


def test_an_event_exactly_on_its_value_counts_as_positive_once():
    detector = EventSet(_lorenz_events())

    class Rec:
        def __init__(self, X):
            self.X = np.asarray(X, dtype=float)

    before, on, after = Rec([2.9, 0, 1, 1]), Rec([3.0, 0, 1, 1]), Rec([3.1, 0, 1, 1])
    values = [detector.evaluate(r, None) for r in (before, on, after)]
    assert [c.name for c in detector.candidates(before, on, values[0], values[1], None)] == ["x_max"]
    assert detector.candidates(on, after, values[1], values[2], None) == []


def test_an_event_on_an_unknown_is_that_component():
    event = Event("V_min", kind="SAT", value=2.0, unknown=1)
    u = np.array([5.0, 7.0, 9.0])
    assert event.function(u, 0.3) == 7.0
    assert event.test(np.append(u, 0.3), None, None) == 5.0
    with_function = Event("V_min", lambda u, lam: u[1], kind="SAT", value=2.0, unknown=1)
    assert with_function.test(np.append(u, 0.3), None, None) == 5.0


@pytest.mark.parametrize("bad", [-1, 1.5, True, "0"])
def test_an_event_unknown_must_be_an_index(bad):
    with pytest.raises(ValueError, match="unknown must be a non-negative integer index"):
        Event("e", unknown=bad)


def test_an_event_needs_a_function_or_an_unknown():
    with pytest.raises(ValueError, match="function must be callable"):
        Event("e")


def test_an_event_on_an_unknown_the_problem_lacks_is_a_clear_error():
    with pytest.raises(ValueError, match="'far': unknown 3 is not an index of the problem's 3 unknowns"):
        _branch(events=(Event("far", value=1.0, unknown=3), Event("near", value=1.0, unknown=0)))


def test_a_terminal_event_on_an_unknown_ends_the_branch_there():
    branch = _branch(events=(Event("x_stop", kind="SAT", value=3.0, unknown=0, stop=True),))
    assert branch.stop_reason.name == "EVENT"
    assert math.isclose(branch.parameter[-1], 1.0 + 9.0 / ex.LORENZ_BETA, abs_tol=1e-9)
