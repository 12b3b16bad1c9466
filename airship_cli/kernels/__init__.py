"""The compiled kernels: the numba entry points of the equations, ahead of time or just in time.

The kernels' sources are plain Python in the model and simulation modules (``model/equations.py``,
``model/trim_equations.py``, ``model/atmosphere.py``, ``simulation/{controls,flight_kernels}.py``), marked
by :mod:`airship_cli.kernels.marks` (no numba import). :mod:`airship_cli.kernels.build` compiles the
entry points listed in :mod:`airship_cli.kernels.signatures` into one extension module of this package
(``make install`` does, once per version of the sources); :mod:`airship_cli.kernels.loader` hands the
callers that module's functions when it was built from the current sources, and numba's
``njit(cache=True)`` dispatchers otherwise. This package imports nothing else of ``airship_cli`` but its errors.
"""
