"""airship_cli: maneuver design for airships by constrained numerical continuation and bifurcation analysis."""

__all__ = ["__version__"]

# The one place of the version: pyproject.toml reads it from here ([tool.setuptools.dynamic]), so a
# command that writes it into a result needs no importlib.metadata (its import and the search of every
# installed distribution's metadata: 20-40 ms of a start).
__version__ = "0.1.0"
