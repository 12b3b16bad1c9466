"""Airship flight dynamics (paper Eqs. 1-22): atmosphere, aerodynamics, vehicle files; pure functions.

Knows nothing about continuation. See docs/vehicle.md for the vehicle file format and conventions.
The equations themselves are :mod:`airship_cli.model.equations` (numpy reference and numba-compiled
from one source); names are imported on first use (loading a vehicle does not load the compiler).
"""

from airship_cli.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "airship_cli.model.dynamics": ("flight_path_angle", "state_derivative", "state_derivative_12", "thrust_N",
                                   "wind_angles", "wind_bank_angle"),
    "airship_cli.model.jacobian": ("fd_jacobian", "state_jacobian"),
    "airship_cli.model.names": ("CONTROLS", "CONTROL_NAMES", "CONTROL_UNITS", "N_CONTROLS", "N_STATES", "OUTPUTS",
                                "OUTPUT_NAMES", "OUTPUT_UNITS", "STATES", "STATE12_NAMES", "STATE12_UNITS",
                                "STATE_NAMES", "STATE_UNITS"),
    "airship_cli.model.outputs": ("outputs",),
    "airship_cli.model.vehicle": ("Limits", "Vehicle", "load_vehicle", "vehicle_from_text"),
})
