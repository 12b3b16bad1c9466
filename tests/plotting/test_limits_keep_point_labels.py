"""``airship plot --xlim/--ylim`` places the axes' text boxes again where they cover no curve (issue 15, last
trial); a point's own boxed label (a flight phase's name on the ground track) stays beside its point."""

from __future__ import annotations

from matplotlib.text import Annotation

from airship_cli.plotting import default_figures
from tests.plotting.synthetic import helix_run, simulation


def _phase_labels(figures):
    return [t for fig in figures.values() for ax in fig.axes for t in ax.texts
            if isinstance(t, Annotation) and t.get_bbox_patch() is not None]


def test_limits_leave_a_phase_label_beside_its_point():
    plain = _phase_labels(default_figures(simulation([helix_run()])))
    limited = _phase_labels(default_figures(simulation([helix_run()]), xlim=(-500.0, 500.0), ylim=(-500.0, 500.0)))
    assert plain and len(limited) == len(plain)
    for before, after in zip(plain, limited, strict=True):
        assert after.xy == before.xy and after.get_position() == before.get_position() == (6, -12)
