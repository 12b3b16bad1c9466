"""Compare a result's flat content (:mod:`tests.golden.canonical`) with its golden copy.

Floats match when ``|now - golden| <= RTOL * max(|golden|, NEAR_ZERO * column max, ABS_FLOOR)``: a
relative tolerance of 1e-9, per dataset column, where values far below the column's largest (or
below ABS_FLOOR in SI) count as near zero and get an absolute tolerance instead, so that rounding
noise on an exact zero (a roll rate of 1e-17 rad/s in straight flight) is not a change. NaN matches
NaN and infinities match by sign. Strings, booleans, integers and shapes must match exactly; the
kinds and number of special points are reported as such.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from tests.golden.canonical import Flat

RTOL = 1e-9
NEAR_ZERO = 1e-6
ABS_FLOOR = 1e-6
# Stability flags, and the spectrum each is judged from: on a row where the golden spectrum has a
# real part equal to zero within the float tolerance (a located Hopf point), the sign of that real
# part is rounding noise, and so is the flag.
STABILITY_FLAGS = {"stable": ("eigenvalues",), "n_unstable": ("eigenvalues",),
                   "stable_altitude": ("eigenvalues_altitude",), "n_unstable_altitude": ("eigenvalues_altitude",),
                   # stable and not stable_altitude: on the boundary when either spectrum is
                   "stable_fixed_density_only": ("eigenvalues", "eigenvalues_altitude")}
# Diagnostics that say how precisely something was located rather than where it is: they are
# compared in magnitude only (within a factor of 10), never to 1e-9.
MAGNITUDE_ONLY = ("special_points/precision",)


@dataclass(frozen=True)
class Difference:
    """One dataset (or attribute) of one case that moved."""

    case: str
    key: str
    change: str               # "value", "shape", "text", "missing", "new", "special points", "dtype"
    size: float = np.inf      # largest relative change (inf for exact-match kinds)
    where: str = ""
    golden: str = ""
    now: str = ""


def _short(value) -> str:
    text = np.array2string(np.asarray(value), precision=12, threshold=6) if np.ndim(value) else repr(
        value.item() if hasattr(value, "item") else value)
    return text if len(text) <= 48 else text[:45] + "..."


def _column_label(key: str, column: int | None, golden: Flat) -> str:
    names = golden.get(key.split("#")[0] + "@names")
    if column is None or names is None or np.ndim(names) != 1 or column >= len(names):
        return key
    return f"{key}[{names[column]}]"


def _float_tolerance(golden: np.ndarray) -> np.ndarray:
    magnitude = np.abs(np.where(np.isfinite(golden), golden, 0.0))
    column_max = magnitude.max(axis=0, keepdims=True) if golden.ndim and golden.shape[0] else magnitude
    return RTOL * np.maximum(np.maximum(magnitude, NEAR_ZERO * column_max), ABS_FLOOR)


def _float_changes(now: np.ndarray, golden: np.ndarray) -> np.ndarray:
    """Each element's change in units of its tolerance (0 where both are NaN or equal infinities)."""
    same = (now == golden) | (np.isnan(now) & np.isnan(golden))
    with np.errstate(invalid="ignore"):
        ratio = np.abs(now - golden) / _float_tolerance(golden)
    ratio = np.where(same, 0.0, ratio)
    return np.where(np.isnan(ratio), np.inf, ratio)


def _compare_floats(case: str, key: str, now: np.ndarray, golden: np.ndarray, ref: Flat) -> Difference | None:
    if key.endswith(MAGNITUDE_ONLY):
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.abs(np.log10(np.abs(now) + 1e-300) - np.log10(np.abs(golden) + 1e-300))
        if not np.any(ratio > 1.0):
            return None
    parts = [(now.real, golden.real), (now.imag, golden.imag)] if golden.dtype.kind == "c" else [(now, golden)]
    worst, where, column = 0.0, None, None
    for a, b in parts:
        ratio = _float_changes(np.asarray(a, float), np.asarray(b, float))
        if ratio.size and ratio.max() > worst:
            worst = float(ratio.max())
            where = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
            column = int(where[1]) if len(where) > 1 else None
    if worst <= 1.0:
        return None
    g, n = golden[where], now[where]
    rel = abs(n - g) / max(abs(g), 1e-300) if np.isfinite(g) and np.isfinite(n) else np.inf
    return Difference(case, _column_label(key, column, ref), "value", float(rel),
                      "row " + ",".join(str(int(i)) for i in where), _short(g), _short(n))


def _special_points(case: str, key: str, now: np.ndarray, golden: np.ndarray) -> Difference | None:
    a, b = Counter(map(str, golden.ravel())), Counter(map(str, now.ravel()))
    if a == b:
        return None
    fmt = lambda c: ", ".join(f"{k}×{v}" for k, v in sorted(c.items())) or "none"  # noqa: E731
    return Difference(case, key.rsplit("/", 1)[0], "special points", np.inf, "", fmt(a), fmt(b))


def _on_the_stability_boundary(key: str, ref: Flat) -> np.ndarray | None:
    """Rows of a stability flag whose golden spectrum (one of the spectra it depends on) has a real part zero
    within tolerance."""
    group, _, name = key.rpartition("/")
    rows = None
    for spectrum_name in STABILITY_FLAGS.get(name, ()):
        spectrum = ref.get(f"{group}/{spectrum_name}")
        if spectrum is None or spectrum.ndim != 2 or (rows is not None and spectrum.shape[0] != rows.shape[0]):
            continue
        real = spectrum.real
        zero = (np.abs(real) <= _float_tolerance(real)).any(axis=1)
        rows = zero if rows is None else rows | zero
    return rows


def _excuse_boundary_rows(key: str, now: np.ndarray, golden: np.ndarray, ref: Flat) -> np.ndarray:
    boundary = _on_the_stability_boundary(key, ref)
    if boundary is None or boundary.shape[0] != now.shape[0] or now.shape != golden.shape:
        return now
    return np.where(boundary, golden, now)


def compare_key(case: str, key: str, now: np.ndarray, golden: np.ndarray, ref: Flat) -> Difference | None:
    """The difference of one key, or None when it matches."""
    now = _excuse_boundary_rows(key, now, golden, ref)
    if key.endswith("special_points/kind"):
        moved = _special_points(case, key, now, golden)
        if moved is not None:
            return moved
    if now.shape != golden.shape:
        return Difference(case, key, "shape", np.inf, "", str(golden.shape), str(now.shape))
    numeric = "fc"
    if golden.dtype.kind in numeric and now.dtype.kind in numeric + "iu":
        return _compare_floats(case, key, now.astype(golden.dtype), golden, ref)
    if golden.dtype.kind != now.dtype.kind and not {golden.dtype.kind, now.dtype.kind} <= set("iu"):
        return Difference(case, key, "dtype", np.inf, "", str(golden.dtype), str(now.dtype))
    unequal = np.asarray(now != golden)
    if not unequal.any():
        return None
    where = np.unravel_index(int(np.argmax(unequal)), unequal.shape) if unequal.ndim else ()
    change = "text" if golden.dtype.kind == "U" else "value"
    return Difference(case, key, change, np.inf, "row " + ",".join(map(str, where)) if where else "",
                      _short(golden[where] if where else golden), _short(now[where] if where else now))


def compare(case: str, now: Flat, golden: Flat) -> list[Difference]:
    """Every key of the case that moved, appeared or disappeared."""
    found = [Difference(case, k, "missing", np.inf, "", "present", "absent") for k in golden if k not in now]
    found += [Difference(case, k, "new", np.inf, "", "absent", "present") for k in now if k not in golden]
    for key in golden.keys() & now.keys():
        moved = compare_key(case, key, now[key], golden[key], golden)
        if moved is not None:
            found.append(moved)
    return sorted(found, key=lambda d: (d.case, -d.size, d.key))


INPUTS = ("/@scenario_yaml", "/@vehicle_yaml", "/@sweep_yaml")


def _size(d: Difference) -> str:
    return "exact" if not np.isfinite(d.size) else f"{d.size:.2e}"


def _case_lines(differences: list[Difference]) -> list[tuple[str, ...]]:
    rows = []
    for case in sorted({d.case for d in differences}):
        mine = [d for d in differences if d.case == case]
        inputs = [d.key.removeprefix("/@") for d in mine if d.key in INPUTS]
        moved = [d for d in mine if d.key not in INPUTS]
        worst = max(moved, key=lambda d: d.size, default=None)
        rows.append((case, ", ".join(inputs) or "-", str(len(moved)),
                     "-" if worst is None else f"{worst.key} ({worst.change} {_size(worst)})"))
    return rows


def _columns(rows: list[tuple[str, ...]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip() for row in rows]


def table(differences: list[Difference], limit: int = 25) -> str:
    """What moved: one line per case (changed inputs, datasets moved, the largest change), then the
    largest individual changes over all cases."""
    lines = _columns([("case", "inputs changed", "datasets moved", "largest change"), *_case_lines(differences)])
    details = sorted((d for d in differences if d.key not in INPUTS), key=lambda d: -d.size)
    if details:
        rows = [("case", "dataset", "change", "max rel", "at", "golden", "now")]
        rows += [(d.case, d.key, d.change, _size(d), d.where, d.golden, d.now) for d in details[:limit]]
        lines += ["", *_columns(rows)]
        if len(details) > limit:
            lines.append(f"(+{len(details) - limit} more)")
    return "\n".join(lines)
