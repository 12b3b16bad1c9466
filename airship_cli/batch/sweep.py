"""Sweep files: a base scenario plus the keys to vary; every combination becomes one task.

```yaml
base: ../level_turn.yaml               # relative to the sweep file
vary:                                  # keys address the scenario YAML (dotted paths)
  constraints.beta_deg: {from: -30, to: 30, step: 5}   # inclusive range (or: num: 13)
  condition.density_kgpm3: {values: [0.075, 0.09]}     # a list of values (or the plain list)
```

Several keys make a grid (the Cartesian product, first key slowest). A key walks the base
document's mappings (the longest existing dotted prefix first, so ``condition.vehicle.propulsion.mode``
finds the vehicle override ``propulsion.mode``) and integer parts index lists
(``continuation.range.1``); missing keys are created. Each task's name is derived from its values
(``level_turn__beta_deg=-25``), so a re-run finds the same files.
"""

from __future__ import annotations

import copy
import itertools
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import yaml
from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, model_validator

from airship_cli.errors import ScenarioError
from airship_cli.yamlio import YamlDocument, load_yaml, validate_document

MAX_TASKS = 100_000
_DOTTED_MAPPINGS = {("condition", "vehicle")}  # mappings whose own keys contain dots


class RangeSpec(BaseModel):
    """An inclusive range of numbers: ``from``, ``to`` and either ``step`` or ``num``."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, populate_by_name=True)

    start: float = Field(alias="from")
    stop: float = Field(alias="to")
    step: float | None = None
    num: int | None = Field(default=None, ge=1, le=MAX_TASKS)

    @model_validator(mode="after")
    def _one_of(self) -> RangeSpec:
        if (self.step is None) == (self.num is None):
            raise ValueError("give exactly one of 'step' or 'num'")
        if self.step is not None and (self.step == 0 or (self.stop - self.start) * self.step < 0):
            raise ValueError("'step' must be non-zero and point from 'from' towards 'to'")
        return self


class ValuesSpec(BaseModel):
    """An explicit list of values: ``{values: [...]}`` (the same as the plain list)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    values: list[Any] = Field(min_length=1)


def _vary_kind(value: Any) -> str | None:
    """Which form a ``vary`` entry is written in, so that only that form's error is reported (an untagged
    union reported the plain list's "Input should be a valid list" for a range with ``step: 0``)."""
    if isinstance(value, RangeSpec | ValuesSpec):
        return type(value).__name__
    if isinstance(value, dict):
        return "ValuesSpec" if "values" in value else "RangeSpec"
    return "list" if isinstance(value, list) else None


VaryEntry = Annotated[
    Annotated[list[Any], Tag("list")]
    | Annotated[RangeSpec, Tag("RangeSpec")]
    | Annotated[ValuesSpec, Tag("ValuesSpec")],
    Discriminator(_vary_kind, custom_error_type="vary_form",
                  custom_error_message="expected a list of values, {values: [...]}, or a range "
                                       "{from: a, to: b, step: h} or {from: a, to: b, num: n}"),
]


class SweepSpec(BaseModel):
    """A whole sweep file."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    base: str = Field(min_length=1)
    description: str = ""
    vary: dict[str, VaryEntry] = Field(min_length=1)


@dataclass(frozen=True)
class SweepTask:
    """One combination of a sweep: its name, values (as written) and scenario YAML text."""

    name: str
    values: tuple[tuple[str, Any], ...]
    text: str


def is_sweep(data: Any) -> bool:
    """Whether a parsed YAML mapping is a sweep file (it has ``base`` and ``vary``)."""
    return isinstance(data, dict) and "vary" in data and "base" in data


def is_sweep_file(path: str | Path) -> bool:
    """Whether a file is a sweep file (False when it cannot be read as a YAML mapping)."""
    try:
        return is_sweep(load_yaml(path, ScenarioError).data)
    except (ScenarioError, OSError):
        return False


def range_values(spec: RangeSpec) -> list[float | int]:
    """The values of an inclusive range (integers when every bound is an integer)."""
    if spec.num is not None:
        if spec.num == 1:
            return [spec.start]
        width = (spec.stop - spec.start) / (spec.num - 1)
        values = [spec.start + i * width for i in range(spec.num)]
    else:
        ratio = (spec.stop - spec.start) / spec.step
        if not math.isfinite(ratio) or ratio >= MAX_TASKS:   # a tiny step: never count to infinity
            raise ValueError(f"the range has more than {MAX_TASKS} values (from {spec.start:g} to {spec.stop:g} "
                             f"in steps of {spec.step:g})")
        count = math.floor(ratio * (1 + 1e-9) + 1e-9) + 1
        if count > MAX_TASKS:
            raise ValueError(f"the range has {count} values (more than {MAX_TASKS})")
        values = [spec.start + i * spec.step for i in range(count)]
    values = [float(f"{v:.12g}") + 0.0 for v in values]
    if all(float(b).is_integer() for b in (spec.start, spec.stop, spec.step or 1.0)) and spec.num is None:
        return [int(v) for v in values]
    return values


def _values(doc: YamlDocument, spec: SweepSpec) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for key, given in spec.vary.items():
        try:
            values = range_values(given) if isinstance(given, RangeSpec) else \
                list(given.values) if isinstance(given, ValuesSpec) else list(given)
        except ValueError as exc:
            raise ScenarioError(str(exc), source=doc.source, key=f"vary.{key}",
                                line=doc.line_of(("vary", key))) from None
        if not values:
            raise ScenarioError("expected at least one value", source=doc.source, key=f"vary.{key}",
                                line=doc.line_of(("vary", key)))
        out[key] = values
    return out


def format_value(value: Any) -> str:
    """A value as it appears in a task name (``-25``, ``0.075``, ``a,b``)."""
    if isinstance(value, bool):
        text = str(value).lower()
    elif isinstance(value, float):
        text = "0" if value == 0 else (str(int(value)) if value.is_integer() else f"{value:.10g}")
    elif isinstance(value, list | tuple):
        text = ",".join(format_value(v) for v in value)
    else:
        text = str(value)
    return re.sub(r"[^A-Za-z0-9_.,+\-]", "_", text)


def _labels(keys: list[str]) -> dict[str, str]:
    last = [k.rpartition(".")[2] for k in keys]
    return {k: (s if last.count(s) == 1 else k) for k, s in zip(keys, last, strict=True)}


def task_name(base_name: str, values: tuple[tuple[str, Any], ...], labels: dict[str, str]) -> str:
    return base_name + "".join(f"__{labels[k]}={format_value(v)}" for k, v in values)


def set_key(data: dict, key: str, value: Any) -> None:
    """Set a dotted key in nested YAML data (see the module docstring); ValueError when impossible."""
    parts, node, walked = key.split("."), data, ()
    while parts:
        if isinstance(node, list):
            index = _list_index(parts[0], node, key)
            if len(parts) == 1:
                node[index] = value
                return
            node, walked, parts = node[index], (*walked, index), parts[1:]
            continue
        if not isinstance(node, dict):
            raise ValueError(f"'{'.'.join(map(str, walked))}' is a value, not a mapping")
        if walked in _DOTTED_MAPPINGS:
            node[".".join(parts)] = value
            return
        cut = next((j for j in range(len(parts), 0, -1) if ".".join(parts[:j]) in node), 1)
        head = ".".join(parts[:cut])
        if cut == len(parts):
            node[head] = value
            return
        if node.get(head) is None:
            node[head] = {}
        node, walked, parts = node[head], (*walked, head), parts[cut:]


def _list_index(part: str, node: list, key: str) -> int:
    try:
        index = int(part)
    except ValueError:
        raise ValueError(f"'{part}' in '{key}' indexes a list and must be an integer") from None
    if not -len(node) <= index < len(node):
        raise ValueError(f"index {index} in '{key}' is outside a list of {len(node)}")
    return index


def _base(doc: YamlDocument, spec: SweepSpec) -> YamlDocument:
    path = Path(spec.base)
    if not path.is_absolute():
        path = Path(doc.source).resolve().parent / path
    if not path.is_file():
        raise ScenarioError(f"base scenario not found: {path}", source=doc.source, key="base",
                            line=doc.line_of(("base",)))
    base = load_yaml(path, ScenarioError)
    if not isinstance(base.data, dict):
        raise ScenarioError("the base scenario is not a mapping of keys", source=str(path), line=1)
    return base


def _task_text(sweep: str, base: YamlDocument, data: dict, values) -> str:
    header = (f"# generated by airship batch from {Path(sweep).name} (base {Path(base.source).name}): "
              + ", ".join(f"{k} = {format_value(v)}" for k, v in values) + "\n")
    return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True, default_flow_style=None)


def expand_sweep(doc: YamlDocument) -> tuple[YamlDocument, list[SweepTask]]:
    """The base scenario's document and the tasks of a parsed sweep file (no validation of tasks)."""
    spec = validate_document(SweepSpec, doc, ScenarioError)
    base = _base(doc, spec)
    values = _values(doc, spec)
    count = math.prod(len(v) for v in values.values())
    if count > MAX_TASKS:
        raise ScenarioError(f"the grid has {count} tasks (more than {MAX_TASKS})", source=doc.source,
                            key="vary", line=doc.line_of(("vary",)))
    labels = _labels(list(values))
    base_name = str(base.data.get("name", Path(base.source).stem))
    tasks = []
    for combo in itertools.product(*values.values()):
        chosen = tuple(zip(values, combo, strict=True))
        data = copy.deepcopy(base.data)
        for key, value in chosen:
            try:
                set_key(data, key, value)
            except ValueError as exc:
                raise ScenarioError(str(exc), source=doc.source, key=f"vary.{key}",
                                    line=doc.line_of(("vary", key))) from None
        tasks.append(SweepTask(task_name(base_name, chosen, labels), chosen,
                               _task_text(doc.source, base, data, chosen)))
    return base, tasks
