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

from importlib import import_module
from importlib.metadata import PackageNotFoundError, version

from .case import Case, CaseError, Store, load_case
from .cases import goland_case

# The solvers (and scipy, panelaero) are imported on first use: reading and checking a
# config, the Snakefile's part in every run, needs only .case.
_LAZY = {
    "flutter_solver": ("VG", "Crossing", "Flutter", "flutter", "vg"),
    "static": ("Divergence", "StaticResponse", "divergence", "static_response"),
    "structure": ("EquivalentPlate", "Galerkin", "equivalent_plate"),
    "vibration": ("Modes", "modes"),
}
_HOME = {name: module for module, names in _LAZY.items() for name in names}


def __getattr__(name: str):
    if name in _HOME:
        return getattr(import_module(f".{_HOME[name]}", __name__), name)
    try:  # a submodule (wingstore.flutter_solver, wingstore.dlm, ...), as before
        return import_module(f".{name}", __name__)
    except ModuleNotFoundError as exc:
        if exc.name != f"{__name__}.{name}":
            raise
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_HOME})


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
