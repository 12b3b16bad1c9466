"""Generic numerical continuation and bifurcation analysis of F(u, λ) = 0.

Knows nothing about airships. u holds the ``n_states`` state variables followed by any extra
unknowns (e.g. freed controls, whose equations are constraints); stability is judged from the
eigenvalues of the n×n state block ∂F[:n]/∂u[:n] only.

Layout: :mod:`.problem` (the protocol), :mod:`.settings` (options and events), :mod:`.kinds` (the table of
special-point kinds), :mod:`.detectors` (how each is detected and located), :mod:`.engine`
(the algorithm), :mod:`.result` (what comes out), with helpers in :mod:`.newton`,
:mod:`.testfunctions`, :mod:`.locate` and :mod:`.normal_form`; :mod:`.examples` holds the
validation problems.
"""

from airship_cli.lazy import lazy_exports

# loaded on first use: the table of kinds (read by the scenario schema) loads no solver
__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "airship_cli.continuation.detectors": ("BRANCH_POINT", "FOLD", "HOPF", "Detector"),
    "airship_cli.continuation.engine": ("BranchRun", "continue_both_directions", "continue_branch", "iter_branch",
                                        "switch_branch", "tangent"),
    "airship_cli.continuation.kinds": ("Field", "Kind", "register_kind"),
    "airship_cli.continuation.newton": ("correct",),
    "airship_cli.continuation.problem": ("Evaluator", "Problem"),
    "airship_cli.continuation.result": ("Branch", "BranchPoint", "CorrectionInfo", "SpecialPoint", "StopReason"),
    "airship_cli.continuation.settings": ("ContinuationSettings", "Event"),
})
