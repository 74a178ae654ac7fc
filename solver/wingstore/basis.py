"""Galerkin trial functions on the dimensionless span eta = x2 / l in [0, 1].

The functions of a field that must vanish at the root together with its
first ``k - 1`` derivatives are the ``k``-fold integrals (from eta = 0) of
the shifted Legendre polynomials P_0 ... P_{n-1}.  Their ``k``-th
derivatives are orthogonal, so the leading stiffness block is diagonal and
the matrices stay well conditioned up to n = 20 and beyond
(docs/theory.md, section 4); raw monomials eta^j would not.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.polynomial import Legendre

__all__ = ["gauss_points", "trial_functions"]


@lru_cache(maxsize=64)
def _coefficients(n: int, clamp: int) -> np.ndarray:
    """Legendre-series coefficients, shape (3, n, n + clamp), of the functions and 2 derivatives.

    The series are in the variable x = 2 eta - 1, derivatives already taken in eta.
    """
    out = np.zeros((3, n, n + clamp))
    for j in range(n):
        phi = Legendre.basis(j, domain=[0.0, 1.0])
        phi = phi.integ(clamp, lbnd=0.0) if clamp else phi
        for d in range(3):
            coef = phi.deriv(d).coef if d else phi.coef
            out[d, j, : coef.size] = coef
    return out


def trial_functions(n: int, clamp: int, eta: np.ndarray,
                    vander: np.ndarray | None = None) -> np.ndarray:
    """Values of the trial functions and their eta-derivatives.

    Parameters
    ----------
    n
        Number of functions.
    clamp
        How many root conditions they satisfy: 0 none, 1 value zero at
        eta = 0, 2 value and slope zero.
    eta
        Points in [0, 1].
    vander
        ``numpy.polynomial.legendre.legvander(2 eta - 1, deg)`` with deg >= n + clamp - 1,
        if the caller has it (its first columns are those of the lower degrees).

    Returns
    -------
    numpy.ndarray
        Shape (3, len(eta), n): the functions, d/deta and d^2/deta^2.

    Examples
    --------
    >>> import numpy as np
    >>> phi = trial_functions(3, 2, np.array([0.0, 1.0]))
    >>> bool(np.allclose(phi[:2, 0], 0.0))
    True
    """
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    coef = _coefficients(n, clamp)
    if vander is None:
        vander = np.polynomial.legendre.legvander(2.0 * eta - 1.0, n + clamp - 1)
    return np.einsum("pk,djk->dpj", vander[:, : n + clamp], coef)


@lru_cache(maxsize=64)
def gauss_points(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre points and weights on [0, 1], exact for polynomials up to degree 2n - 1."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w
