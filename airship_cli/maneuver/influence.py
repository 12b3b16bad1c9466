"""The paper's condition that freed controls must influence the constrained outputs.

At the start trim, the steady-state sensitivity of the constrained outputs g to the freed controls p
(holding f(x, p) = 0) is S = g_p − g_x f_x⁻¹ f_p. A nearly singular S (relative to its largest
singular value) means some constraint is barely moved by the freed controls: the branch will be
ill-conditioned or fail, and the user is warned.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from airship_cli.continuation import Evaluator
from airship_cli.maneuver.problem import ManeuverProblem

CONDITION_LIMIT = 1e8


def steady_sensitivity(mp: ManeuverProblem, u0: np.ndarray, lam0: float) -> np.ndarray | None:
    """S (k × k) at the start point; None when f_x is singular (e.g. a neutral mode)."""
    n = mp.problem.n_states
    jac = Evaluator(mp.problem).jacobian(np.append(np.asarray(u0, dtype=float), lam0))[:, :-1]
    fx, fp, gx, gp = jac[:n, :n], jac[:n, n:], jac[n:, :n], jac[n:, n:]
    try:
        return gp - gx @ np.linalg.solve(fx, fp)
    except np.linalg.LinAlgError:
        return None


def influence_warnings(mp: ManeuverProblem, u0: np.ndarray, lam0: float) -> Iterator[str]:
    """Warnings when the freed controls barely move the constrained outputs at the start."""
    if mp.layout is None or not mp.scenario.free:
        return
    sens = steady_sensitivity(mp, u0, lam0)
    if sens is None or not np.all(np.isfinite(sens)):
        yield "cannot judge the influence of the freed controls: the state Jacobian is singular at the start"
        return
    singular = np.linalg.svd(sens, compute_uv=False)
    condition = singular[0] / singular[-1] if singular[-1] > 0 else np.inf
    if condition > CONDITION_LIMIT:
        yield (f"the freed controls ({', '.join(mp.scenario.free)}) barely influence the constrained outputs "
               f"at the start: condition number of their steady-state sensitivity is {condition:.2g}; "
               "free controls that act on the constraints (the paper's rule)")
