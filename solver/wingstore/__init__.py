"""wingstore: aeroelasticity of shear-deformable swept wings carrying external stores.

A reproduction of Gern & Librescu, "Static and Dynamic Aeroelasticity of
Advanced Aircraft Wings Carrying External Stores" (AIAA J. 36(7), 1998).

Examples
--------
>>> import wingstore
>>> case = wingstore.goland_case()
>>> [round(float(f), 2) for f in wingstore.modes(case, count=2).frequencies_hz]
[7.66, 15.23]
"""

from importlib.metadata import PackageNotFoundError, version

from .case import Case, CaseError, Store, load_case
from .cases import goland_case
from .flutter_solver import VG, Crossing, Flutter, flutter, vg
from .static import Divergence, StaticResponse, divergence, static_response
from .structure import EquivalentPlate, Galerkin, equivalent_plate
from .vibration import Modes, modes

try:
    __version__ = version("wingstore")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"

__all__ = [
    "VG",
    "Case",
    "CaseError",
    "Crossing",
    "Divergence",
    "EquivalentPlate",
    "Flutter",
    "Galerkin",
    "Modes",
    "StaticResponse",
    "Store",
    "__version__",
    "divergence",
    "equivalent_plate",
    "flutter",
    "goland_case",
    "load_case",
    "modes",
    "static_response",
    "vg",
]
