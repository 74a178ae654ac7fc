"""Free vibration of the wing with its stores (the paper's section "Free Vibration")."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .case import Case, load_case
from .structure import Galerkin

__all__ = ["Modes", "label_modes", "modes"]

#: Span stations (eta) at which mode shapes are reported.
SHAPE_ETA = np.linspace(0.0, 1.0, 21)


@dataclass(frozen=True)
class Modes:
    """Natural modes, ascending in frequency.

    Attributes
    ----------
    frequencies_hz
        Natural frequencies, Hz.
    labels
        ``"1st bending"``, ``"1st torsion"``, ... by the mode's share of strain energy.
    bending_share
        Fraction of each mode's strain energy that is bending (and bending shear).
    eta
        Span stations of the mode shapes.
    heave, twist
        Mode shapes h (m) and theta (rad) at ``eta``, one row per mode,
        scaled so that the larger of max|h|/b and max|theta| is 1.
    vectors
        Galerkin amplitudes, one column per mode, normalised to unit modal mass.
    """

    frequencies_hz: np.ndarray
    labels: tuple[str, ...]
    bending_share: np.ndarray
    eta: np.ndarray
    heave: np.ndarray
    twist: np.ndarray
    vectors: np.ndarray


def _ordinal(k: int) -> str:
    suffix = "th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix}"


def character(bending_share: float) -> str:
    """"bending" if bending holds at least half of the strain energy, else "torsion"."""
    return "bending" if bending_share >= 0.5 else "torsion"


def label_modes(bending_share: np.ndarray) -> tuple[str, ...]:
    """Name modes "1st bending", "1st torsion", ... counting each family separately.

    Examples
    --------
    >>> label_modes(np.array([0.99, 0.02, 0.97]))
    ('1st bending', '1st torsion', '2nd bending')
    """
    count = {"bending": 0, "torsion": 0}
    out = []
    for share in bending_share:
        family = character(share)
        count[family] += 1
        out.append(f"{_ordinal(count[family])} {family}")
    return tuple(out)


def bending_energy_share(gal: Galerkin, vectors: np.ndarray) -> np.ndarray:
    """Share of bending in the strain energy of each column of ``vectors``."""
    total = (vectors * (gal.stiffness @ vectors)).sum(axis=0)
    bend = (vectors * (gal.bending_stiffness @ vectors)).sum(axis=0)
    return np.clip(bend / total, 0.0, 1.0)


def modes(case: Case | dict, count: int | None = None) -> Modes:
    """Natural frequencies and mode shapes of the wing with its stores.

    Solves K x = w^2 M x as the symmetric-definite problem M x = (1/w^2) K x,
    so massless fields (f2, g2 without rotary inertia) give no spurious modes.

    Parameters
    ----------
    case
        The configuration (a :class:`~wingstore.Case` or its dict form).
    count
        Number of modes to return; default: every mode the basis resolves.

    Examples
    --------
    >>> from wingstore import goland_case
    >>> m = modes(goland_case(), count=3)
    >>> [round(float(f), 1) for f in m.frequencies_hz]
    [7.7, 15.2, 38.8]
    >>> m.labels  # the 38.8 Hz mode holds more torsion than bending strain energy
    ('1st bending', '1st torsion', '2nd torsion')
    """
    return galerkin_modes(Galerkin(load_case(case)), count)


def eigh(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """scipy.linalg.eigh(a, b) of symmetric a and positive definite b, through the LAPACK
    driver it calls (dsygvd), without its checks of the input: those cost as much again
    as the solve at the sizes of a modal basis."""
    w, v, info = scipy.linalg.lapack.dsygvd(a, b, itype=1, jobz="V", uplo="L")
    if info:
        raise np.linalg.LinAlgError(f"dsygvd: info = {info}")
    return w, v


def natural_modes(gal: Galerkin, count: int | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Angular frequencies (rad/s), mass-normalised vectors (size, modes) and bending
    shares of :func:`modes` in the discretisation ``gal``, without the mode shapes."""
    mu, vec = eigh(gal.mass, gal.stiffness)
    order = np.argsort(mu)[::-1]
    mu, vec = mu[order], vec[:, order]
    keep = mu > 1e-12 * mu[0]
    mu, vec = mu[keep], vec[:, keep]
    if count is not None:
        mu, vec = mu[:count], vec[:, :count]
    vec = vec / np.sqrt((vec * (gal.mass @ vec)).sum(axis=0))
    return 1.0 / np.sqrt(mu), vec, bending_energy_share(gal, vec)


def galerkin_modes(gal: Galerkin, count: int | None = None) -> Modes:
    """:func:`modes` of the case of ``gal`` in that discretisation (a solver that has
    assembled it already)."""
    case = gal.case
    omega, vec, share = natural_modes(gal, count)
    q = gal.at(SHAPE_ETA)
    heave, twist = (q["h"] @ vec).T, (q["theta"] @ vec).T
    b = case.wing.chord / 2.0
    size = np.maximum(np.abs(heave).max(axis=1) / b, np.abs(twist).max(axis=1))
    pick = np.where(np.abs(heave).max(axis=1) / b >= np.abs(twist).max(axis=1),
                    heave[np.arange(len(omega)), np.abs(heave).argmax(axis=1)] / b,
                    twist[np.arange(len(omega)), np.abs(twist).argmax(axis=1)])
    sign = np.sign(pick) / size
    return Modes(
        frequencies_hz=omega / (2.0 * np.pi),
        labels=label_modes(share),
        bending_share=share,
        eta=SHAPE_ETA.copy(),
        heave=heave * sign[:, None],
        twist=twist * sign[:, None],
        vectors=vec,
    )
