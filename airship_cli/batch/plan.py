"""From the files a user names (scenarios and sweep files) to validated batch tasks.

Every task is validated by the normal scenario loader on the client before anything is submitted:
a bad scenario or sweep raises :class:`~airship_cli.errors.ScenarioError` naming the file, key and
line (for a sweep, the ``vary`` entry that produced the bad value).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from airship_cli.batch.fingerprint import fingerprint
from airship_cli.batch.sweep import expand_sweep, is_sweep
from airship_cli.batch.tasks import Kind, Task, kind_of
from airship_cli.errors import InputError, ScenarioError
from airship_cli.yamlio import YamlDocument, load_yaml


@dataclass(frozen=True)
class BatchPlan:
    """The tasks of a batch in order, and the sweep keys they vary (empty for plain scenarios)."""

    tasks: tuple[Task, ...]
    sweep_keys: tuple[str, ...] = ()
    sweep_texts: dict[str, str] = field(default_factory=dict)   # sweep file -> its YAML text


def _kind(doc: YamlDocument) -> Kind:
    if not isinstance(doc.data, dict):
        raise ScenarioError("expected a mapping of keys at the top of the file", source=doc.source, line=1)
    kind = kind_of(doc.data)
    if kind is None:
        raise ScenarioError("neither a scenario this batch can run (a 'continuation' section, or "
                            "'kind: simulation') nor a sweep file ('base' and 'vary')", source=doc.source, line=1)
    return kind


def _inputs(kind: Kind, text: str, scenario) -> str:
    """The task's fingerprint; "" (never reused) when a file it reads cannot be read now."""
    try:
        return fingerprint(text, kind.inputs(scenario))
    except (OSError, InputError):
        return ""


def _scenario_task(doc: YamlDocument) -> Task:
    kind = _kind(doc)
    base_dir = Path(doc.source).resolve().parent
    scenario = kind.validate(doc.text, doc.source, base_dir)
    return Task(name=scenario.name, kind=kind.name, text=doc.text, source=doc.source, base_dir=str(base_dir),
                inputs=_inputs(kind, doc.text, scenario))


def _task_error(sweep: YamlDocument, task_name: str, keys: list[str], exc: InputError) -> ScenarioError:
    """Point a task's validation error at the ``vary`` entry that caused it (when one did)."""
    hit = next((k for k in keys if exc.key and (exc.key == k or exc.key.startswith(k + ".")
                                                or k.startswith(exc.key + "."))), None)
    if hit is not None:
        return ScenarioError(f"task {task_name}: {exc.message}", source=sweep.source, key=f"vary.{hit}",
                             line=sweep.line_of(("vary", hit)))
    where = f" (key '{exc.key}')" if exc.key else ""
    return ScenarioError(f"task {task_name}: {exc.message}{where}", source=sweep.source, key="vary",
                         line=sweep.line_of(("vary",)))


def _sweep_tasks(doc: YamlDocument) -> list[Task]:
    base, expanded = expand_sweep(doc)
    kind = _kind(base)
    base_dir = Path(base.source).resolve().parent
    kind.validate(base.text, base.source, base_dir)  # errors of the base itself point at the base file
    tasks = []
    for item in expanded:
        source = f"{doc.source} [{item.name}]"
        try:
            scenario = kind.validate(item.text, source, base_dir)
        except InputError as exc:
            raise _task_error(doc, item.name, [k for k, _ in item.values], exc) from None
        tasks.append(Task(name=item.name, kind=kind.name, text=item.text, source=source,
                          base_dir=str(base_dir), values=item.values,
                          inputs=_inputs(kind, item.text, scenario)))
    return tasks


def _check_unique(tasks: list[Task]) -> None:
    seen: dict[str, Task] = {}
    for task in tasks:
        if task.name in seen:
            raise InputError(f"two tasks are named '{task.name}' (from {seen[task.name].source} and "
                             f"{task.source}); task names must be unique", source=task.source)
        seen[task.name] = task


def plan_batch(paths: list[str | Path]) -> BatchPlan:
    """Read and validate every named file; a sweep file expands into one task per combination."""
    if not paths:
        raise InputError("name at least one scenario or sweep file")
    tasks: list[Task] = []
    keys: dict[str, None] = {}
    texts: dict[str, str] = {}
    for path in paths:
        doc = load_yaml(path, ScenarioError)
        if is_sweep(doc.data):
            found = _sweep_tasks(doc)
            texts[doc.source] = doc.text
            keys.update((k, None) for task in found for k, _ in task.values)
            tasks.extend(found)
        else:
            tasks.append(_scenario_task(doc))
    _check_unique(tasks)
    return BatchPlan(tuple(tasks), tuple(keys), texts)
