"""Write a calibrated vehicle file: the input text with the fitted values replaced, comments kept."""

from __future__ import annotations

import re

from airship_cli.errors import InputError


def _format(value: float) -> str:
    """Six significant digits that YAML reads back as a float (1e+06 would be a string: 1.0e+06)."""
    text = f"{value:.6g}"
    mantissa, e, exponent = text.partition("e")
    if "." not in mantissa and mantissa.lstrip("-").isdigit():
        mantissa += ".0"
    return mantissa + e + exponent


def fitted_vehicle_text(vehicle, values: dict[str, float], sigmas: dict[str, float] | None = None,
                        label: str = "airship calibrate") -> str:
    """``vehicle.source_text`` with each dotted key's value replaced by ``values[key]``.

    The key's line keeps its comment, prefixed by ``FITTED (<label>, ±σ)``. Keys must be written in
    block style on their own line in the file (the calibration keys of a vehicle are).
    """
    doc = getattr(vehicle, "_doc", None)
    if doc is None or not doc.lines:
        raise InputError("the vehicle has no source text to rewrite", source=vehicle.source)
    lines = vehicle.source_text.splitlines(keepends=True)
    for key, value in values.items():
        path = tuple(key.split("."))
        number = doc.lines.get(path)
        leaf = re.escape(path[-1])
        pattern = re.compile(rf"^(?P<head>\s*{leaf}[ \t]*:[ \t]*)(?P<value>[^#\s{{}}\[\],][^#\r\n]*?)(?P<gap>[ \t]*)"
                             rf"(?P<comment>#[^\r\n]*)?(?P<end>\r?\n?)$")
        found = pattern.match(lines[number - 1]) if number is not None else None
        if found is None:
            raise InputError("cannot rewrite this key: write it on its own line (block style) in the "
                             "vehicle file", source=vehicle.source, key=key, line=number)
        sigma = (sigmas or {}).get(key)
        tag = f"FITTED ({label}" + (f", ±{sigma:.2g}" if sigma is not None and sigma == sigma else "") + ")"
        old = (found["comment"] or "#").lstrip("#").strip()
        old = re.sub(r"^FITTED \([^)]*\)[;:]?\s*", "", old)
        comment = f"# {tag}" + (f"; {old}" if old else "")
        gap = found["gap"] if found["gap"] else "  "
        lines[number - 1] = f"{found['head']}{_format(value)}{gap}{comment}{found['end']}"
    return "".join(lines)
