"""Finding the first trim (or, of a generic model, equilibrium) of a branch: the user's guess, or a search.

:func:`find_start` first runs the engine's Newton corrector from the start guesses (the scenario's
``start`` values; for the airship the grid of airspeeds and angles of attack below): the first trim
inside the model's valid domain (:mod:`airship_cli.model.domain`) is taken as it is (the V = 0 root
is not; a generic model's guess only when it already is an equilibrium). Only when Newton reaches
none does the search run (and import ``scipy.optimize``): bounded ``least_squares`` from every guess
first, then Powell's hybrid method (``hybr``, MINPACK's ``fsolve``) and Levenberg-Marquardt (``lm``)
from the same guesses: a local minimum of ‖f‖ that stalls one solver is often passed by another.
When all fail, :func:`find_start` reports the best residual and where it stalled (a
:class:`~airship_cli.errors.RunError`, exit 1: the input was valid, the run failed).
"""

from __future__ import annotations

import contextlib
import itertools
import math
from dataclasses import dataclass

import numpy as np

from airship_cli.continuation import ContinuationSettings, Evaluator, correct
from airship_cli.errors import ConvergenceError, RunError, ScenarioError
from airship_cli.maneuver.problem import ManeuverProblem
from airship_cli.model.domain import TRIM_DOMAIN_TEXT, trim_box, trim_in_domain
from airship_cli.model.names import CONTROLS, STATES
from airship_cli.scenario.callables import ModelFunctionError
from airship_cli.units import display_text

# default guesses for the search (SI): airspeeds and angles of attack tried in turn
_SEARCH_SPEEDS = (12.0, 15.0, 8.0, 18.0, 5.0, 22.0)
_SEARCH_ALPHAS = (0.0, -0.05, 0.05, -0.1, 0.1)
_DEFAULT_CONTROL = {"throttle": 0.3}
SEARCH_ITERATIONS = 60  # per guess; a guess that has not converged by then rarely does
FOUND = 1e-5            # ‖f‖ below which a searched point is handed to the Newton corrector
FALLBACK_METHODS = ("hybr", "lm")   # scipy.optimize.root methods tried after least_squares


@dataclass(frozen=True)
class StartSearch:
    """The outcome of a start search: the best point, its residual norm and how it was reached."""

    point: np.ndarray | None      # None when no solver returned a finite, plausible point
    residual_norm: float
    method: str                   # "least_squares", "hybr" or "lm" (of the best point)
    runs: int                     # solver runs made
    edge: tuple[str, ...] = ()    # the unknowns of the best point on the trim domain's edge (then no start)

    @property
    def found(self) -> bool:
        return self.point is not None and self.residual_norm < FOUND and not self.edge


def what_is_sought(mp: ManeuverProblem) -> str:
    """'trim' for the airship, 'equilibrium' for a generic model."""
    return "trim" if mp.layout is not None else "equilibrium"


def initial_guess(mp: ManeuverProblem, speed: float = 12.0, alpha: float = 0.0) -> np.ndarray:
    """A guess of the unknowns from the scenario's start values, constraints and defaults."""
    scenario = mp.scenario
    problem = mp.problem
    names = list(problem.unknown_names)
    u = np.zeros(problem.n_unknowns)
    if mp.layout is None:
        for name, value in scenario.start_states.items():
            u[names.index(name)] = value
        return u
    u[names.index("V")] = speed
    u[names.index("alpha")] = alpha
    targets = {c.quantity.name: c.value for c in scenario.constraints}
    if scenario.parameter.kind == "constraint":
        targets[scenario.parameter.name] = scenario.parameter.start
    for name, value in targets.items():
        if name in names[: mp.layout.n_states]:
            u[names.index(name)] = value
    u[names.index("theta")] = u[names.index("alpha")] + targets.get("gamma", 0.0)
    for name in scenario.free:
        u[names.index(name)] = _DEFAULT_CONTROL.get(name, 0.0)
    for name, value in {**scenario.start_states, **scenario.start_controls}.items():
        u[names.index(name)] = value
    return u


def _scales(mp: ManeuverProblem) -> np.ndarray:
    names = mp.problem.unknown_names
    return np.array([10.0 if n == "V" else 1.0 for n in names])


def _guesses(mp: ManeuverProblem) -> list[np.ndarray]:
    user_guess = bool(mp.scenario.start_states or mp.scenario.start_controls)
    guesses = [initial_guess(mp)] if user_guess or mp.layout is None else []
    if mp.layout is not None:
        guesses += [initial_guess(mp, v, a) for v, a in itertools.product(_SEARCH_SPEEDS, _SEARCH_ALPHAS)]
    return guesses


def correction_settings(mp: ManeuverProblem) -> ContinuationSettings:
    """The engine settings of the scenario's Newton correction at a fixed parameter (its tolerance)."""
    return ContinuationSettings(newton_tol=mp.scenario.newton_tol)


_SOLVER_FAILURES = (ConvergenceError, ValueError, FloatingPointError, np.linalg.LinAlgError)


def newton_start(mp: ManeuverProblem, lam0: float, guess: np.ndarray) -> np.ndarray | None:
    """The engine's Newton correction of ``guess`` at ``lam0``: the trim when it converges to one inside
    the model's valid domain, else None. A generic model has no valid domain that would tell a far-off
    root from the one meant (the CO-oxidation guess of issue 18 runs to negative concentrations): its
    guess is taken only when it already solves f = 0 to the tolerance, else the search decides."""
    try:
        with np.errstate(all="ignore"):
            u, info = correct(mp.problem, guess, lam0, correction_settings(mp))
    except _SOLVER_FAILURES:
        return None
    if mp.layout is None and info.iterations > 0:
        return None
    return u if np.all(np.isfinite(u)) and _plausible(mp, u, lam0, with_controls=True) else None


def newton_from_guesses(mp: ManeuverProblem, lam0: float) -> np.ndarray | None:
    """The first plausible trim (equilibrium) the engine's Newton reaches from the start guesses, in
    the search's order (the airship: the user's guess, then the grid of airspeeds and angles of
    attack); None when it reaches none (e.g. only the trivial V = 0 root)."""
    for guess in _guesses(mp):
        u = newton_start(mp, lam0, guess)
        if u is not None:
            return u
    return None


def _least_squares(mp: ManeuverProblem, lam0: float, jacobian):
    from scipy.optimize import least_squares  # loaded only when a search runs (Newton from the guess failed)

    residual = mp.problem.residual

    def solve(guess: np.ndarray) -> np.ndarray:
        return least_squares(lambda u: residual(u, lam0), guess, jac=jacobian, x_scale=_scales(mp),
                             xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=SEARCH_ITERATIONS,
                             bounds=_bounds(mp)).x
    return solve


def _root(mp: ManeuverProblem, lam0: float, jacobian, method: str):
    from scipy.optimize import root  # loaded only when a search runs

    residual = mp.problem.residual
    options = {"maxfev": 20 * SEARCH_ITERATIONS, "xtol": 1e-14} if method == "hybr" else \
        {"maxiter": 20 * SEARCH_ITERATIONS, "xtol": 1e-14, "ftol": 1e-14}

    def solve(guess: np.ndarray) -> np.ndarray:
        return root(lambda u: residual(u, lam0), guess, jac=jacobian, method=method, options=options).x
    return solve


def search(mp: ManeuverProblem, lam0: float, tol: float = 1e-10,
           methods: tuple[str, ...] = ("least_squares", *FALLBACK_METHODS)) -> StartSearch:
    """Each method from every guess in turn, until ‖f‖ < tol; the best finite, plausible point."""
    evaluator = Evaluator(mp.problem)

    def jacobian(u: np.ndarray) -> np.ndarray:
        return evaluator.jacobian(np.append(u, lam0))[:, :-1]

    best, best_norm, best_method, runs, edge = None, math.inf, "", 0, ()
    for method in methods:
        solve = _least_squares(mp, lam0, jacobian) if method == "least_squares" else \
            _root(mp, lam0, jacobian, method)
        for guess in _guesses(mp):
            runs += 1
            try:
                with np.errstate(all="ignore") if method != "least_squares" else contextlib.nullcontext():
                    x = solve(guess)
                    norm = float(np.linalg.norm(mp.problem.residual(x, lam0)))
            except (ValueError, FloatingPointError, np.linalg.LinAlgError):
                continue
            if np.all(np.isfinite(x)) and norm < best_norm and _plausible(mp, x, lam0, with_controls=False):
                best, best_norm, best_method, edge = x, norm, method, _edge(mp, x)
            if best_norm < tol and not edge:
                return StartSearch(best, best_norm, best_method, runs)
        if best_norm < FOUND and not edge:
            break
    return StartSearch(best, best_norm, best_method, runs, edge)


def search_start(mp: ManeuverProblem, lam0: float, tol: float = 1e-10) -> np.ndarray | None:
    """Newton from the start guesses, else a least-squares search from them: the trim, or the best
    point with a small residual, or None."""
    newton = newton_from_guesses(mp, lam0)
    if newton is not None:
        return newton
    found = search(mp, lam0, tol, methods=("least_squares",))
    return found.point if found.found else None


_SI_UNITS = {q.name: q.unit for q in (*STATES, *CONTROLS)}


def point_text(mp: ManeuverProblem, u: np.ndarray) -> str:
    """The first unknowns of a point as people read them (an airship's angles in degrees, with units)."""
    names = mp.problem.unknown_names or tuple(f"u{i}" for i in range(u.size))
    units = _SI_UNITS if mp.layout is not None else {}
    shown = ", ".join(f"{n} = {display_text(v, units[n]) if n in units else f'{v:.6g}'}"
                      for n, v in zip(names[:8], u[:8], strict=False))
    return shown + (", …" if len(names) > 8 else "")


def _edge(mp: ManeuverProblem, u: np.ndarray) -> tuple[str, ...]:
    """The unknowns of a searched point that sit on the edge of the trim domain: the bounded search stopped
    there on its way to a root outside (V → 0: no flight), so the point is no start."""
    if mp.layout is None:
        return ()
    names = mp.problem.unknown_names
    low, high = trim_box(names)
    on = np.isclose(u, low, rtol=0.0, atol=1e-9) | np.isclose(u, high, rtol=0.0, atol=1e-9)
    return tuple(n for n, at in zip(names, on, strict=True) if at)


def correction_failure(mp: ManeuverProblem, guess: np.ndarray, lam0: float, exc: ConvergenceError) -> str:
    """Why the start point found does not become a trim: its residual and where it is, and how Newton ended."""
    q = mp.scenario.parameter.quantity
    with np.errstate(all="ignore"):
        start_norm = float(np.linalg.norm(mp.problem.residual(guess, lam0)))
    ended = f"{exc.residual_norm:.3g}" if math.isfinite(exc.residual_norm) else "nan (diverged)"
    return (f"Newton's corrector does not converge to a{'n' if mp.layout is None else ''} {what_is_sought(mp)} at "
            f"{q.key} = {q.to_user(lam0):g} from the start point found (‖f‖ = {start_norm:.3g} at "
            f"{point_text(mp, guess)}); it ended at ‖f‖ = {ended}; give a 'start' guess nearer a trim "
            "or move continuation.start")


def find_start(mp: ManeuverProblem, lam0: float) -> np.ndarray:
    """The trim (equilibrium) at ``lam0`` by Newton from the start guesses, or a point near one found by
    the search, for the Newton corrector; RunError when none is found."""
    newton = newton_from_guesses(mp, lam0)
    if newton is not None:
        return newton
    found = search(mp, lam0)
    if found.found:
        return found.point
    q = mp.scenario.parameter.quantity
    methods = ", ".join(("least_squares", *FALLBACK_METHODS))
    box = f" ({TRIM_DOMAIN_TEXT})" if mp.layout is not None else ""
    stalled = (f"the best residual ‖f‖ = {found.residual_norm:.3g} ({found.method}) at {point_text(mp, found.point)}"
               if found.point is not None else f"no solver returned a finite, plausible point{box}")
    if found.edge:
        stalled += (f", on the edge of the trim domain ({TRIM_DOMAIN_TEXT}) in {', '.join(found.edge)}: "
                    "the root it runs "
                    "to lies outside, no flight")
    raise RunError(f"no {what_is_sought(mp)} found at {q.key} = {q.to_user(lam0):g}: {found.runs} runs of "
                   f"{methods} from the start guess{'es' if mp.layout is not None else ''} did not converge; "
                   f"{stalled}; give a better 'start' guess or move continuation.start")


def _bounds(mp: ManeuverProblem) -> tuple[np.ndarray, np.ndarray]:
    """Search box: the model's valid domain for a trim (the trivial V = 0 'trim' is not a flight)."""
    if mp.layout is not None:
        return trim_box(mp.problem.unknown_names)
    n = mp.problem.n_unknowns
    return np.full(n, -np.inf), np.full(n, np.inf)


def _plausible(mp: ManeuverProblem, u: np.ndarray, lam: float, with_controls: bool) -> bool:
    """Reject trims outside the model's valid domain: too slow, angles wrapped past ±90°, and
    ``with_controls`` a surface deflected past 90° or a tilt past 180°. Newton's full steps can run far
    from the guess to such a root (the tight turn of issue 13 from V = 12 m/s: aileron −121°), so its
    root must lie in the whole domain; the search stays near its guesses, and what it finds keeps being
    judged by the states alone (a scenario whose only trims deflect a surface past 90° still runs, and
    its limits report the surface)."""
    if mp.layout is None:
        return True
    x, controls, _ = mp.layout.split(u, lam)
    return trim_in_domain(x, controls if with_controls else None)


def check_model_at_start(scenario) -> float:
    """Call a generic model at the start point (also on two columns when ``batched``); ‖f‖ there.

    What ``airship validate`` adds to loading: a model that raises at the start point, or returns
    the wrong number of values (e.g. a 2-state function declared with 3 states), or a ``batched: true``
    model that is not vectorised, is a :class:`~airship_cli.errors.ScenarioError` naming the key
    (exit 2). The same failures in a run are run failures (exit 1)."""
    system = scenario.system
    names = system.state_names
    x0 = np.array([float(scenario.start_states.get(n, 0.0)) for n in names])
    params = {**system.parameters, scenario.parameter.name: scenario.parameter.start}
    try:
        norm = float(np.linalg.norm(system.function(x0.copy(), dict(params))))
    except ModelFunctionError as exc:
        raise ScenarioError(f"{exc} at the start point; does it take the {len(names)} states of model.states "
                            f"({', '.join(names)}) and the parameters of model.parameters?",
                            source=scenario.source, key="model.function") from None
    if system.batched:
        columns = np.column_stack([x0, x0])
        batch = {k: np.full(2, float(v)) for k, v in params.items()}
        try:
            system.function(columns, batch)
        except ModelFunctionError as exc:
            raise ScenarioError(str(exc), source=scenario.source, key="model.batched") from None
    return norm
