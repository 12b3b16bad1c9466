"""Estimated errors of the normal-form coefficients of codimension-2 points (issue 15): 0 with
analytic derivatives; with finite differences the change of the coefficient when every difference
step is halved and doubled — small, and covering the true error, on smooth models; large, and
shown as such by the CLI's table, on a model whose fifth derivative does not exist at the point."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.cli.curves_display import coefficient_texts
from airship_cli.continuation import ContinuationSettings
from airship_cli.continuation.codim2 import (
    TwoParameterEvaluator,
    TwoParameterProblem,
    continue_fold_curve,
    continue_hopf_curve,
)
from airship_cli.continuation.codim2 import examples as ex
from airship_cli.continuation.codim2.forms import MultilinearForms
from airship_cli.continuation.kinds import kind


def settings(**kw) -> ContinuationSettings:
    base = dict(initial_step=0.05, max_step=0.2, max_points=200, parameter_min=-1.0, parameter_max=1.0)
    base.update(kw)
    return ContinuationSettings(**base)


def bautin_gh(problem: TwoParameterProblem):
    curve = continue_hopf_curve(problem, [0.0, 0.0], 0.0, -1.0, 1.0, settings())
    (gh,) = [p for p in curve.points if p.kind == "GH"]
    return gh


def differences_only(problem: TwoParameterProblem) -> TwoParameterProblem:
    """The same residual with neither derivatives nor a Jacobian: the generic difference path."""
    return TwoParameterProblem(residual=problem.residual, n_unknowns=problem.n_unknowns, batched=True,
                               parameter_names=problem.parameter_names)


def bautin_with(term, weight: float) -> TwoParameterProblem:
    """The Bautin normal form plus ``weight * term(x)`` in the first component."""
    base = ex.bautin().residual

    def residual(u, b1, b2):
        r = base(u, b1, b2)
        return np.stack([r[0] + weight * term(u[0]), r[1]])
    return TwoParameterProblem(residual=residual, n_unknowns=2, batched=True, parameter_names=("beta1", "beta2"))


def test_l2_from_analytic_derivatives_is_exact_with_zero_error():
    gh = bautin_gh(ex.bautin())
    assert gh.coefficients["l2"] == pytest.approx(-4.0, abs=1e-8)
    assert gh.coefficients["l2_error"] == 0.0
    assert coefficient_texts(gh.coefficients)[0] == "l2 = -4"


@pytest.mark.parametrize("make", [differences_only, lambda p: dataclasses.replace(p, derivative=None)],
                         ids=["no_jacobian_no_derivative", "jacobian_only"])
def test_l2_by_differences_matches_minus_four_within_its_small_stated_error(make):
    gh = bautin_gh(make(ex.bautin()))
    l2, error = gh.coefficients["l2"], gh.coefficients["l2_error"]
    assert 0.0 < error < 1e-4 * 4.0
    assert abs(l2 + 4.0) <= error
    assert coefficient_texts(gh.coefficients)[0].startswith("l2 = -4 (error ")


def test_cusp_and_bogdanov_takens_coefficients_by_differences_carry_small_errors():
    cusp = continue_fold_curve(differences_only(ex.cusp()), [1.0], -2.0, 3.0,
                               settings(parameter_max=3.0, direction=-1))
    (cp,) = [p for p in cusp.points if p.kind == "CP"]
    assert cp.coefficients["c"] == pytest.approx(-1.0, abs=1e-9) and 0.0 <= cp.coefficients["c_error"] < 1e-9
    bt_problem = differences_only(ex.bogdanov_takens(-1.0))
    fold = continue_fold_curve(bt_problem, [-0.5, 0.0], 0.25, 1.0, settings(parameter_min=-1.0, direction=-1))
    (bt,) = [p for p in fold.points if p.kind == "BT"]
    for name, exact in (("a", 1.0), ("b", -1.0)):
        assert bt.coefficients[name] == pytest.approx(exact, abs=1e-6)
        assert 0.0 <= bt.coefficients[f"{name}_error"] < 1e-6


@pytest.mark.parametrize(("weight", "verdict"), [(0.1, "sign only"), (1.0, "undetermined")])
def test_l2_of_a_model_without_a_fifth_derivative_gets_a_large_error_and_the_table_says_so(weight, verdict):
    """x³|x| is C³ but not C⁴ at x = 0 (odd: the central stencils see it): its fifth difference
    derivative grows as 1/step, so l2 moves with the step and the estimate says how much."""
    gh = bautin_gh(bautin_with(lambda x: x ** 3 * np.abs(x), weight))
    l2, error = gh.coefficients["l2"], gh.coefficients["l2_error"]
    assert error > 0.5 * abs(l2) and error > 0.1
    text = coefficient_texts(gh.coefficients)[0]
    assert verdict in text and "l2 = " not in text


def test_step_factor_scales_every_difference_step_and_must_be_positive():
    ev = TwoParameterEvaluator(differences_only(ex.bautin()))
    X = np.array([0.0, 0.0, 0.0, 0.0])
    widths = []
    for factor in (1.0, 2.0):
        forms = MultilinearForms(ev, X, factor)
        seen = []
        inner = ev.f_batch
        ev.f_batch = lambda cols, seen=seen, inner=inner: (seen.append(np.max(np.abs(cols[:2]))), inner(cols))[1]
        forms(np.array([1.0, 0.0]), np.array([1.0, 0.0]), np.array([1.0, 0.0]))
        ev.f_batch = inner
        widths.append(max(seen))
    assert widths[1] == pytest.approx(2.0 * widths[0], rel=1e-12)
    with pytest.raises(ValueError, match="step_factor must be positive"):
        MultilinearForms(ev, X, 0.0)


def test_the_table_of_kinds_declares_each_coefficient_with_its_error():
    assert kind("GH").field_names() == ("l2", "l2_error", "omega")
    assert kind("CP").field_names() == ("c", "c_error")
    assert kind("BT").field_names() == ("a", "a_error", "b", "b_error")
    assert all(f.unit == "1" for label in ("GH", "CP", "BT") for f in kind(label).records if f.name != "omega")
