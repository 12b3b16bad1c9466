"""Two-parameter continuation: curves of fold and Hopf points and their codimension-2 points.

Generic (knows nothing about airships). A :class:`TwoParameterProblem` F(u, p1, p2) = 0 has
u = [n states, extra unknowns]; a fold is a singularity of the full N×N ∂F/∂u, a Hopf point one
of the n×n state block. Curves are minimally augmented systems (Govaerts; as MATCONT) continued by
the engine's own loop: :mod:`.fold`, :mod:`.hopf` (with :mod:`.bordered`, :mod:`.augmented` and
:mod:`.plane`: the first Lyapunov coefficient from the derivatives the Hopf system's Jacobian takes),
test functions in :mod:`.spectrum` and the systems, normal-form coefficients in
:mod:`.coefficients`, the runs in :mod:`.curve`, results in :mod:`.result`; the small dense algebra of
a curve point (bordered solves, the Hopf system's Jacobian rows, l1, the difference stencils) compiled
in :mod:`.dense` (issue 15: a curve point at most 3× a branch point).
"""

from .curve import continue_fold_curve, continue_hopf_curve
from .problem import TwoParameterEvaluator, TwoParameterProblem
from .result import CODIM2_KINDS, Codim2Point, Curve

__all__ = ["CODIM2_KINDS", "Codim2Point", "Curve", "TwoParameterEvaluator", "TwoParameterProblem",
           "continue_fold_curve", "continue_hopf_curve"]
