"""The table of special-point kinds: one row per kind, read by every layer.

A row (:class:`Kind`) says what a kind is called, how it is drawn (a matplotlib marker and colour,
as plain strings: nothing here imports matplotlib), which fields of its own a located point
records (names and SI units: the columns of the special-point tables of result files), whether a
scenario may select it in ``detect:``, whether it ends a stability or feasibility interval and
whether sweep summaries count it. The engine's detectors (:mod:`.detectors`) carry the kind's
label; the scenario schema, the maneuver layer, batch summaries, the CLI's tables and the figures
read the rest from here.

Adding a kind from outside the library: ``register_kind(Kind("XV", ..., detector=factory))``, where
``factory(problem)`` returns the :class:`.detectors.Detector` that ``detect: [XV]`` runs (see
docs/scenarios.md). This module imports nothing heavy: the scenario schema reads it at start-up.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

LEVEL_BRANCH = "branch"   # a point on a branch of equilibria (the engine's kinds, SAT, user events)
LEVEL_CURVE = "curve"     # a codimension-2 point on a fold or Hopf curve (continuation/codim2)
LEVEL_CYCLE = "cycle"     # a bifurcation of limit cycles (continuation/periodic)
LEVELS = (LEVEL_BRANCH, LEVEL_CURVE, LEVEL_CYCLE)


@dataclass(frozen=True)
class Field:
    """A value a located point of a kind records: its name (the column of result files), SI unit,
    what it is, the symbol of its column in the CLI's special-point table and whether that table
    shows it."""

    name: str
    unit: str
    description: str = ""
    symbol: str = ""
    shown: bool = True

    @property
    def heading(self) -> str:
        return f"{self.symbol or self.name} [{self.unit}]"


@dataclass(frozen=True)
class Kind:
    """One kind of special point.

    - ``label``: what files, tables and ``detect:`` call it ("LP", "H" …); ``name``: what people
      read ("fold"); ``legend``/``locus``: the figure legend's entry and the sweep locus's name
      (default "<name> (<label>)" and "<name> locus").
    - ``marker``, ``color``: matplotlib marker and colour of its points.
    - ``records``: the fields of its own a located point carries (``SpecialPoint.data``).
    - ``selectable``: may be named in a scenario's ``detect:`` list (then ``detector(problem)``
      gives the detector, or the engine has it built in); ``default_detect``: in the default list.
    - ``ends_stability``/``ends_feasibility``: a located point of the kind ends a stable (feasible)
      interval of a branch; ``counted``: a column of the sweep summaries' ``special_counts``;
      ``named``: its points are told apart by their name (events: ``V_max``, ``rudder_min``).
    - ``level``: where it lives (:data:`LEVELS`): on branches, on two-parameter curves, on cycles.
    """

    label: str
    name: str
    marker: str = "o"
    color: str = "black"
    legend: str = ""
    locus: str = ""
    records: tuple[Field, ...] = ()
    selectable: bool = False
    default_detect: bool = False
    ends_stability: bool = False
    ends_feasibility: bool = False
    counted: bool = False
    named: bool = False
    level: str = LEVEL_BRANCH
    detector: Callable[[Any], Any] | None = None

    def __post_init__(self) -> None:
        if not (isinstance(self.label, str) and self.label):
            raise ValueError(f"Kind.label must be a non-empty string such as 'LP', got {self.label!r}")
        if not (isinstance(self.name, str) and self.name):
            raise ValueError(f"Kind {self.label}: name must be a non-empty string")
        if self.level not in LEVELS:
            raise ValueError(f"Kind {self.label}: level must be one of {', '.join(LEVELS)}, got {self.level!r}")
        if self.detector is not None and not callable(self.detector):
            raise ValueError(f"Kind {self.label}: detector must be callable as detector(problem)")
        names = [f.name for f in self.records]
        if len(set(names)) != len(names):
            raise ValueError(f"Kind {self.label}: recorded fields must have distinct names, got {names}")

    @property
    def legend_text(self) -> str:
        return self.legend or f"{self.name} ({self.label})"

    @property
    def locus_text(self) -> str:
        return self.locus or f"{self.name} locus"

    def field_names(self) -> tuple[str, ...]:
        return tuple(f.name for f in self.records)


def _fields(*rows: tuple) -> tuple[Field, ...]:
    return tuple(Field(*row) for row in rows)


_ERROR = ("estimated absolute error of {} (its change when the difference steps are scaled by 1/2 and 2; "
          "0 with analytic derivatives)")

_BUILTIN = (
    Kind("LP", "fold", "^", "#1f77b4", legend="fold (LP)", selectable=True, default_detect=True,
         ends_stability=True, counted=True),
    Kind("H", "Hopf", "s", "#d62728", legend="Hopf (H sub/super: sub-/supercritical)",
         records=_fields(("frequency", "rad/s", "ω of the crossing pair", "ω"),
                         ("period", "s", "2π/ω", "T", False),
                         ("lyapunov", "1", "first Lyapunov coefficient (> 0 subcritical; tables: the note)",
                          "l1", False)),
         selectable=True, default_detect=True, ends_stability=True, counted=True),
    Kind("BP", "branch point", "D", "#2ca02c", legend="branch point (BP)", locus="branch points",
         selectable=True, default_detect=True, ends_stability=True, counted=True),
    Kind("SAT", "saturation", "X", "#ff7f0e", legend="saturation", ends_feasibility=True, counted=True,
         named=True),
    Kind("USER", "event", "*", "#9467bd", legend="event", counted=True, named=True),
    Kind("DOMAIN", "edge of the domain", "s", "#7f7f7f", legend="edge of the model's domain"),
    Kind("CP", "cusp", "P", "#1f77b4",
         records=_fields(("c", "1", "cusp coefficient"), ("c_error", "1", _ERROR.format("c"))), level=LEVEL_CURVE),
    Kind("BT", "Bogdanov–Takens", "D", "#2ca02c",
         records=_fields(("a", "1", "normal-form coefficient a"), ("a_error", "1", _ERROR.format("a")),
                         ("b", "1", "normal-form coefficient b"), ("b_error", "1", _ERROR.format("b"))),
         level=LEVEL_CURVE),
    Kind("ZH", "zero-Hopf", "h", "#9467bd", records=_fields(("omega", "rad/s", "ω of the Hopf pair")),
         level=LEVEL_CURVE),
    Kind("GH", "generalised Hopf", "*", "#e377c2",
         records=_fields(("l2", "1", "second Lyapunov coefficient"), ("l2_error", "1", _ERROR.format("l2")),
                         ("omega", "rad/s", "ω of the Hopf pair")),
         level=LEVEL_CURVE),
    Kind("HH", "double Hopf", "p", "#8c564b",
         records=_fields(("omega1", "rad/s", "ω of the first pair"), ("omega2", "rad/s", "ω of the second pair")),
         level=LEVEL_CURVE),
    Kind("LPC", "fold of cycles", "^", "#1f77b4", level=LEVEL_CYCLE),
    Kind("PD", "period doubling", "v", "#9467bd", level=LEVEL_CYCLE),
    Kind("NS", "Neimark–Sacker", "o", "#ff7f0e", level=LEVEL_CYCLE),
)

_REGISTRY: dict[str, Kind] = {k.label: k for k in _BUILTIN}
BUILTIN_LABELS = frozenset(_REGISTRY)


def register_kind(row: Kind, replace: bool = False) -> Kind:
    """Add ``row`` to the table (a built-in label cannot be replaced; another one only with
    ``replace=True``) and return it."""
    if not isinstance(row, Kind):
        raise TypeError(f"register_kind needs a Kind, got {type(row).__name__}")
    if row.label in BUILTIN_LABELS and _REGISTRY[row.label] is not row:
        raise ValueError(f"kind {row.label!r} is built in and cannot be replaced")
    if row.label in _REGISTRY and not replace and _REGISTRY[row.label] != row:
        raise ValueError(f"kind {row.label!r} is already registered (pass replace=True to replace it)")
    _REGISTRY[row.label] = row
    return row


def unregister_kind(label: str) -> None:
    """Remove a registered (not built-in) kind; no error when it is not registered."""
    if label in BUILTIN_LABELS:
        raise ValueError(f"kind {label!r} is built in and cannot be removed")
    _REGISTRY.pop(label, None)


def kind(label: str) -> Kind:
    """The row of ``label``; an unknown label (an event's own kind) gets a row of its own that
    draws and names it like a user event."""
    row = _REGISTRY.get(label)
    if row is not None:
        return row
    return Kind(label, "event", legend=f"event ({label})", named=True)


def kinds(level: str | None = LEVEL_BRANCH) -> tuple[Kind, ...]:
    """The registered kinds of ``level`` (None: all), in registration order."""
    return tuple(k for k in _REGISTRY.values() if level is None or k.level == level)


def selectable_labels() -> tuple[str, ...]:
    """The labels a scenario's ``detect:`` may name."""
    return tuple(k.label for k in kinds() if k.selectable)


def default_detect() -> tuple[str, ...]:
    """The labels detected when a scenario names none."""
    return tuple(k.label for k in kinds() if k.selectable and k.default_detect)


def counted_labels() -> tuple[str, ...]:
    """The columns of ``special_counts`` in sweep summaries."""
    return tuple(k.label for k in kinds() if k.counted)


def branch_fields(labels=()) -> tuple[Field, ...]:
    """The recorded fields of the built-in branch kinds and of the kinds ``labels`` (those of a
    table's points), each name once: the extra columns of a branch's special-point table (a point
    that does not record one has NaN there). The built-in ones are always there, so a file's
    layout does not depend on which kinds were found or registered."""
    out: dict[str, Field] = {}
    rows = [k for k in kinds() if k.label in BUILTIN_LABELS]
    rows += [kind(label) for label in dict.fromkeys(labels) if label not in BUILTIN_LABELS]
    for row in rows:
        for f in row.records:
            out.setdefault(f.name, f)
    return tuple(out.values())
