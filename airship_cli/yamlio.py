"""YAML input with line numbers, and validation errors that name the file, key and line.

Every user file (scenario, vehicle, calibration targets) is read through :func:`load_yaml` and
validated with pydantic models; :func:`input_error_from_validation` turns pydantic's first error into
an :class:`~airship_cli.errors.InputError` naming the file, the dotted key path, the line and what was
expected.
"""

from __future__ import annotations

import copy
import os
import re
import stat
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

import yaml
from pydantic import BaseModel, ValidationError

from airship_cli.errors import InputError

KeyPath = tuple[str | int, ...]

# Limits of every input file (documented in docs/scenarios.md): the largest shipped file is 13 kB and
# about 2 000 values; beyond these an input is refused at once (PyYAML reads ~50 000 values/s).
MAX_INPUT_BYTES = 1 << 20  # 1 MiB
MAX_VALUES = 20_000        # scalars, lists and mappings in one file
MAX_DEPTH = 50             # nesting of lists and mappings


@dataclass(frozen=True)
class YamlDocument:
    """A parsed YAML mapping with the 1-based line of every key path."""

    data: Any
    source: str
    text: str
    lines: dict[KeyPath, int] = field(default_factory=dict)

    def line_of(self, path: KeyPath) -> int | None:
        """Line of the deepest known prefix of ``path`` (None when unknown)."""
        for cut in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:cut]))
            if line is not None:
                return line
        return None


class _LineLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases (``*name``, ``<<: *name``): no input file needs them, and they
    allow self-references and exponential "alias bombs"; and files of more than MAX_VALUES values
    or nested deeper than MAX_DEPTH, as soon as the parser gets there."""

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self._values = 0
        self._depth = 0

    def compose_node(self, parent, index):
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            raise yaml.composer.ComposerError(None, None, f"aliases (*{event.anchor}) are not supported; "
                                              "write the value out", event.start_mark)
        self._values += 1
        if self._values > MAX_VALUES:
            raise yaml.composer.ComposerError(None, None, f"more than {MAX_VALUES} values in one file; "
                                              "input files are limited to that", event.start_mark)
        if self._depth >= MAX_DEPTH:
            raise yaml.composer.ComposerError(None, None, f"lists and mappings nested deeper than {MAX_DEPTH} "
                                              "levels", event.start_mark)
        self._depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _duplicate_key(node: yaml.Node) -> tuple[str, int, int] | None:
    """(key, first line, repeated line) of the first mapping key written twice in the document."""
    stack = [node]
    while stack:
        current = stack.pop()
        if isinstance(current, yaml.MappingNode):
            seen: dict[str, int] = {}
            for key_node, value_node in current.value:
                key = str(key_node.value)
                line = key_node.start_mark.line + 1
                if key in seen:
                    return key, seen[key], line
                seen[key] = line
                stack.append(value_node)
        elif isinstance(current, yaml.SequenceNode):
            stack.extend(current.value)
    return None


def _record(node: yaml.Node, path: KeyPath, lines: dict[KeyPath, int]) -> None:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            child = (*path, key)
            lines[child] = key_node.start_mark.line + 1
            _record(value_node, child, lines)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            child = (*path, index)
            lines[child] = item.start_mark.line + 1
            _record(item, child, lines)


# libyaml (in PyYAML's wheels) parses about ten times faster than the Python loader; absent, the Python one.
_C_LOADER = getattr(yaml, "CSafeLoader", None)
# Characters libyaml scans otherwise than PyYAML's Python scanner (a tab, '?' or '!' inside a plain scalar,
# a tag, the Unicode line breaks, a byte order mark): a text with any of them is left to the Python loader,
# whose messages these are ('?' and '!' only outside comments: a comment with no quote before it on its line).
_PYTHON_ONLY = re.compile("[\t\r\x85\u2028\u2029\ufeff]")
_PYTHON_ONLY_OUTSIDE_COMMENTS = re.compile("[?!]")
_COMMENT = re.compile("^([^'\"\n#]*?)(?:(?<= )|^)#.*$", re.MULTILINE)


def _libyaml_reads_alike(text: str) -> bool:
    """Whether libyaml scans the text as the Python scanner does (see _PYTHON_ONLY)."""
    if _PYTHON_ONLY.search(text) or yaml.reader.Reader.NON_PRINTABLE.search(text):
        return False
    return not _PYTHON_ONLY_OUTSIDE_COMMENTS.search(_COMMENT.sub(r"\1", text))


def _within_limits(root: yaml.Node) -> bool:
    """Whether a composed tree passes _LineLoader's checks: no alias (libyaml composes one as the same
    node object reached twice), at most MAX_VALUES nodes, none nested deeper than MAX_DEPTH."""
    seen: set[int] = set()
    stack = [(root, 1)]
    while stack:
        node, depth = stack.pop()
        if id(node) in seen or depth > MAX_DEPTH or len(seen) >= MAX_VALUES:
            return False
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            stack.extend((child, depth + 1) for pair in node.value for child in pair)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((child, depth + 1) for child in node.value)
    return True


def _fast_composed(text: str) -> tuple[Any, yaml.Node | None] | None:
    """(loader, node tree) composed by libyaml when the text passes every check of the Python loader;
    None when libyaml is absent or the text is refused (a syntax error, a character the Python reader
    refuses, an alias, a limit): the Python loader then decides, with its message, line and column."""
    if _C_LOADER is None or not _libyaml_reads_alike(text):
        return None
    loader = _C_LOADER(text)
    try:
        node = loader.get_single_node()
        if node is None or _within_limits(node):
            return loader, node
    except yaml.YAMLError:
        pass
    loader.dispose()
    return None


def _composed(text: str) -> tuple[Any, yaml.Node | None]:
    """(loader, node tree) of the text: libyaml's, or the Python loader's (which raises on bad input)."""
    fast = _fast_composed(text)
    if fast is not None:
        return fast
    loader = _LineLoader(text)
    try:
        return loader, loader.get_single_node()
    except BaseException:
        loader.dispose()
        raise


def parse_yaml(text: str, source: str, error_cls: type[InputError] = InputError) -> YamlDocument:
    """Parse YAML text into a :class:`YamlDocument`; syntax errors become ``error_cls``."""
    try:
        loader, node = _composed(text)
        try:
            twice = _duplicate_key(node) if node is not None else None
            if twice is not None:
                key, first, again = twice
                raise error_cls(f"key '{key}' is given twice (first on line {first}); give it once",
                                source=source, line=again)
            data = loader.construct_document(node) if node is not None else None
        finally:
            loader.dispose()
    except yaml.reader.ReaderError as exc:  # a control character or another unreadable character
        line, column = line_column(text, exc.position)
        what = f"character U+{exc.character:04X}" if isinstance(exc.character, int) else "character"
        raise error_cls(f"not valid YAML: {what} is not allowed in a YAML file (a control character?)",
                        source=source, line=line, column=column) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        column = mark.column + 1 if mark is not None else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise error_cls(f"not valid YAML: {problem}", source=source, line=line, column=column) from None
    except (ValueError, TypeError, RecursionError) as exc:  # e.g. unhashable keys
        raise error_cls(f"not valid YAML: {exc}", source=source) from None
    lines: dict[KeyPath, int] = {}
    if node is not None:
        _record(node, (), lines)
    return YamlDocument(data=data, source=source, text=text, lines=lines)


_C_DUMPER = getattr(yaml, "CSafeDumper", None)
_PLAIN_TEXT = re.compile("[ -~]*")   # printable ASCII


def _dumps_alike(data: Any) -> bool:
    """Whether libyaml's emitter writes ``data`` as PyYAML's Python emitter does: keys non-empty strings,
    strings printable ASCII (libyaml wraps long escaped strings elsewhere and writes an empty key
    otherwise), values None, bool, int, float, str, lists and mappings."""
    stack = [data]
    while stack:
        item = stack.pop()
        if isinstance(item, dict):
            if not all(isinstance(k, str) and k and _PLAIN_TEXT.fullmatch(k) for k in item):
                return False
            stack.extend(item.values())
        elif isinstance(item, list):
            stack.extend(item)
        elif isinstance(item, str):
            if not _PLAIN_TEXT.fullmatch(item):
                return False
        elif item is not None and not isinstance(item, (bool, int, float)):
            return False
    return True


def dump_yaml(data: Any) -> str:
    """``yaml.safe_dump(data, sort_keys=False)``, the same text, by libyaml (about five times faster)
    where it writes the same text."""
    if _C_DUMPER is not None and _dumps_alike(data):
        return yaml.dump(data, Dumper=_C_DUMPER, sort_keys=False)
    return yaml.safe_dump(data, sort_keys=False)


def line_column(text: str, position: int) -> tuple[int, int]:
    """1-based (line, column) of the character at ``position`` of ``text``."""
    line = text.count("\n", 0, position) + 1
    return line, position - (text.rfind("\n", 0, position) + 1) + 1


def read_input_text(path: str | Path, error_cls: type[InputError] = InputError) -> str:
    """The UTF-8 text of a regular file of at most MAX_INPUT_BYTES (newlines made ``\n``, as
    ``Path.read_text`` does); a folder, a device, a pipe, a larger file or bytes that are not UTF-8
    become ``error_cls`` (never a read that blocks or fills the memory)."""
    path = Path(path)
    try:
        info = path.stat()
    except FileNotFoundError:
        raise error_cls("file not found", source=str(path)) from None
    except OSError as exc:
        raise error_cls(f"cannot read the file: {exc.strerror or exc}", source=str(path)) from None
    if stat.S_ISDIR(info.st_mode):
        raise error_cls("is a folder; expected a YAML file", source=str(path))
    if not stat.S_ISREG(info.st_mode):
        raise error_cls("is not a regular file (a device or a pipe?); expected a YAML file", source=str(path))
    try:
        with open(path, "rb", opener=_nonblocking) as handle:
            data = handle.read(MAX_INPUT_BYTES + 1)
    except OSError as exc:
        raise error_cls(f"cannot read the file: {exc.strerror or exc}", source=str(path)) from None
    if len(data) > MAX_INPUT_BYTES:
        raise error_cls(f"the file is larger than {MAX_INPUT_BYTES} bytes (1 MiB), the limit of an input file",
                        source=str(path))
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = len(data[data.rfind(b"\n", 0, exc.start) + 1: exc.start].decode("utf-8", "replace")) + 1
        raise error_cls(f"not UTF-8 text: byte 0x{data[exc.start]:02x} cannot be read (save the file as UTF-8)",
                        source=str(path), line=line, column=column) from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


def _nonblocking(path: str, flags: int) -> int:
    """Open without blocking: a file replaced by a pipe after the check must not hang the read."""
    return os.open(path, flags | getattr(os, "O_NONBLOCK", 0))


_PARSED: dict[tuple, YamlDocument] = {}   # small files parsed before, by source and exact text
_PARSED_MAX_FILES, _PARSED_MAX_CHARS = 64, 64_000


def load_yaml(path: str | Path, error_cls: type[InputError] = InputError) -> YamlDocument:
    """Read (see :func:`read_input_text`) and parse a YAML file; any problem becomes ``error_cls``.

    A small file read again with the same text (a vehicle file for every task of a sweep) is not
    parsed again: the caller gets its own copy of the data."""
    text = read_input_text(path, error_cls)
    key = (str(path), error_cls, text)
    doc = _PARSED.get(key) if len(text) <= _PARSED_MAX_CHARS else None
    if doc is None:
        doc = parse_yaml(text, str(path), error_cls)
        if len(text) <= _PARSED_MAX_CHARS:
            if len(_PARSED) >= _PARSED_MAX_FILES:
                _PARSED.pop(next(iter(_PARSED)))
            _PARSED[key] = doc
    return replace(doc, data=copy.deepcopy(doc.data))


def dotted(path: KeyPath) -> str:
    """``("constraints", 0, "value")`` -> ``"constraints[0].value"``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def input_error_from_validation(exc: Any, doc: YamlDocument,
                                error_cls: type[InputError] = InputError,
                                prefix: KeyPath = (), model: Any = None) -> InputError:
    """Turn a pydantic ``ValidationError`` into an ``error_cls`` for its first error (``model``,
    the pydantic model validated, lets an unknown key list the keys allowed there)."""
    first = exc.errors(include_url=False)[0]
    path = _key_path(prefix, first.get("loc", ()), doc)
    kind = first.get("type", "")
    message = first.get("msg", "invalid value")
    if kind == "extra_forbidden":
        message = "unknown key"
        allowed = _allowed_keys(model, tuple(first.get("loc", ()))[:-1]) if model is not None else []
        if allowed:
            message += f"; expected one of: {', '.join(allowed)}"
    elif kind == "missing":
        message = "required key is missing"
    elif kind in ("model_type", "model_attributes_type", "dict_type"):
        # pydantic names its class ("a valid dictionary or instance of ContinuationSpec"): say what the file needs
        message = "expected a mapping of keys (key: value lines, or {key: value, ...})"
        if "input" in first:
            message += f" (got {_short(first['input'])})"
    elif "input" in first and kind not in ("value_error", "assertion_error"):
        message += f" (got {_short(first['input'])})"
    message = message.removeprefix("Value error, ")
    return error_cls(message, source=doc.source, key=dotted(path) or None, line=doc.line_of(path))


_TYPE_TAGS = {"float", "int", "str", "bool", "none", "list", "dict", "tuple", "literal", "union"}


def _key_path(prefix: KeyPath, loc: tuple, doc: YamlDocument) -> KeyPath:
    """pydantic's error location as the file's key path: without the union members, types and
    validator names pydantic puts into it (``jones_delaurier``, ``float``, ``function-after[...]``)
    unless the file has such a key there."""
    path: KeyPath = tuple(prefix)
    for i, part in enumerate(loc):
        absent = isinstance(part, str) and (*path, part) not in doc.lines
        tag = isinstance(part, str) and (part.startswith("function-") or "[" in part or part.lower() in _TYPE_TAGS
                                         or part[:1].isupper())   # a union member's class name (RangeSpec)
        if absent and (tag or i < len(loc) - 1):   # a missing key may only be the last part
            continue
        path = (*path, part)
    return path


def _allowed_keys(model: Any, loc: tuple) -> list[str]:
    """The keys the pydantic ``model`` allows in the mapping at pydantic location ``loc`` ([] when
    unknown); a union member named in ``loc`` (its tag or class name) selects that member."""
    candidates = _models_in(model)
    for part in loc:
        if isinstance(part, int) or not candidates:
            continue
        named = [m for m in candidates if m.__name__ == part or part in _literal_values(m)]
        if len(candidates) > 1 and named:
            candidates = named
            continue
        fields = [f for m in candidates for name, f in m.model_fields.items() if part in (name, f.alias)]
        candidates = _models_in(fields[0].annotation) if fields else []
    if len(candidates) != 1:
        return []
    return sorted(f.alias or name for name, f in candidates[0].model_fields.items())


def _models_in(annotation: Any) -> list:
    """The pydantic models inside an annotation (``M``, ``M | None``, ``list[M]``, ``A | B`` …)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for arg in get_args(annotation) for m in _models_in(arg)]


def _literal_values(model) -> set:
    return {v for f in model.model_fields.values() if get_origin(f.annotation) is Literal
            for v in get_args(f.annotation)}


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def validate_document(model: Any, doc: YamlDocument, error_cls: type[InputError] = InputError,
                      context: dict | None = None) -> Any:
    """Validate ``doc.data`` against the pydantic ``model``; errors become ``error_cls``."""
    if not isinstance(doc.data, dict):
        raise error_cls("expected a mapping of keys at the top of the file", source=doc.source, line=1)
    try:
        return model.model_validate(doc.data, context=context)
    except ValidationError as exc:
        raise input_error_from_validation(exc, doc, error_cls, model=model) from None
