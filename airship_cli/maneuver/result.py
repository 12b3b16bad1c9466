"""Results of a continuation run as plain data: branches of trims with their special points.

The record types live in :mod:`airship_cli.results.records` (results are the sink of the data flow: the
producers import them from there); these names are re-exported for the maneuver layer and the API.
"""

from airship_cli.results.records import (
    NO_MARGIN,
    ContinuationResult,
    DesignMargin,
    RunHeader,
    SpecialPointRecord,
    TrimBranch,
)

__all__ = ["NO_MARGIN", "ContinuationResult", "DesignMargin", "RunHeader", "SpecialPointRecord", "TrimBranch"]
