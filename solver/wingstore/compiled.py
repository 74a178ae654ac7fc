"""The compiled part of the flutter solver (``_pk.c``): the p-k speed march, its Newton
iteration and the scalar functions of its aerodynamic families (docs/theory.md section 8).

It is a C extension built with the package (pyproject.toml); an import error says so if
it is missing, or older than its source (after an edit or a checkout that changed it).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

_SOURCES = [Path(__file__).with_name(name) for name in ("_pk.c", "_newton.h")]
_REBUILD = "install the package again: make .venv/.installed-stamp, or pip install -e ."

try:
    from . import _pk
except ImportError as error:
    raise ImportError(f"wingstore: error: the compiled part of the flutter solver is not "
                      f"built ({error}); {_REBUILD}") from None
for _source in _SOURCES:
    if _source.exists() and _source.stat().st_mtime > Path(_pk.__file__).stat().st_mtime:
        raise ImportError(f"wingstore: error: {_pk.__file__} is older than {_source}; "
                          f"{_REBUILD}")

__all__ = ["Kernel", "columns", "hidden", "march", "solve", "use"]

#: The aerodynamic families of _pk.c's kernels: name -> (its code, its number of terms J).
FAMILIES = _pk.FAMILIES
#: The compiled solve's matrices are stored by columns padded to a multiple of WIDTH.
WIDTH = _pk.WIDTH
#: The builds of the Newton iteration this machine runs ("avx2": AVX2 with FMA; "any"),
#: the one in use when the module is loaded first (``use`` switches).
BUILDS = _pk.BUILDS


@dataclass(frozen=True)
class Kernel:
    """psi_j of Eq. T8.3 for a stack of cases of one aerodynamic family, and their
    derivatives in p (at fixed w), w and V (``_pk.c``, ``psi``): strip theory's five
    scalars of Eq. T8.2 with each case's Theodorsen function (``flags``: the rational fit
    of Eq. 23, whose coefficients are ``params``), or the doublet lattice's eight of a
    piece of Eq. T7b.6 (``params``: its knots)."""

    family: str
    flags: np.ndarray  # uint8, one per case
    params: np.ndarray  # float64

    @property
    def code(self) -> int:
        return FAMILIES[self.family][0]

    @property
    def terms(self) -> int:
        return FAMILIES[self.family][1]

    def __call__(self, lanes: np.ndarray, p: np.ndarray, w: np.ndarray, v: np.ndarray,
                 k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """coef (len(p), 4, J): psi and its derivatives in p, w and V of roots p of cases
        ``lanes`` at w, speed v and reduced frequency k; and each root's piece of k."""
        m = len(p)
        coef = np.empty((m, 4, self.terms), dtype=complex)
        piece = np.empty(m, dtype=np.int64)
        _pk.kernel(self.code, self.flags, self.params,
                   *(np.ascontiguousarray(a, dtype=t) for a, t in (
                       (lanes, np.int64), (p, complex), (w, float), (v, float), (k, float))),
                   coef, piece)
        return coef, piece


def kernel(family: str, flags: np.ndarray, params: np.ndarray) -> Kernel:
    """A :class:`Kernel` with its arrays in the types _pk.c reads."""
    return Kernel(family, np.ascontiguousarray(flags, dtype=np.uint8),
                  np.ascontiguousarray(params, dtype=float))


#: use(build=None): the build of the Newton iteration in use, "avx2" (AVX2 with FMA, where
#: the machine has it) or "any", after switching to ``build`` if given;
#: solve(stack, model, v, p, x, dp, dx, done, tol, iterations): flutter_solver._Stack.solve;
#: march(stack, start_p, start_vec, stops, until, divergence, near, stop_p, stop_ok,
#: controlled, reached): flutter_solver._march (their arguments: _pk.c, py_solve, py_march).
solve, march, hidden, use = _pk.solve, _pk.march, _pk.hidden, _pk.use


def columns(a: np.ndarray) -> np.ndarray:
    """Square matrices a (..., r, r) as _pk.c's solve reads them: their columns, each
    padded with zeros to a multiple of WIDTH longer than r (the bordered system's r + 1)."""
    r = a.shape[-1]
    out = np.zeros((*a.shape[:-1], -(-(r + 1) // WIDTH) * WIDTH))
    out[..., :r] = np.swapaxes(a, -1, -2)
    return out
