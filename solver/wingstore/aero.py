"""Strip-theory aerodynamics of the swept wing (paper Eqs. 18-19).

Loads act on the wing only; aerodynamic loads on the stores are neglected,
as in the paper's results.
"""

from __future__ import annotations

import math

import numpy as np

from .case import Case
from .structure import Galerkin

__all__ = ["aerodynamic_offset", "lift_slope", "static_aero"]


def lift_slope(case: Case) -> float:
    """Sectional lift-curve slope a0 per radian.

    ``"finite-span"`` is the paper's Eq. (18): a0 = 2 pi AR / (AR + 4 cos L),
    AR = 2 l / c; a number is used as given.

    Examples
    --------
    >>> from wingstore import goland_case
    >>> round(lift_slope(goland_case()), 4)
    3.927
    """
    a0 = case.aero.lift_slope
    if a0 == "finite-span":
        ar = case.wing.aspect_ratio
        return 2.0 * math.pi * ar / (ar + 4.0 * math.cos(math.radians(case.wing.sweep)))
    return float(a0)


def aerodynamic_offset(case: Case) -> float:
    """e, the distance (m) of the aerodynamic centre ahead of the elastic axis."""
    return (case.wing.elastic_axis - case.aero.aerodynamic_centre) * case.wing.chord


def static_aero(gal: Galerkin) -> tuple[np.ndarray, np.ndarray]:
    """Aerodynamic stiffness per unit q_n and rigid-angle load per unit q_n theta_0.

    Virtual work of L = q_n c a0 theta_eff and M = e L (Eq. 18) with
    theta_eff = theta_0 + theta - h' tan L (Eq. 19):
    ``delta W = q_n delta s^T (A s + b theta_0)``.  A is not symmetric once
    the wing is swept.
    """
    case = gal.case
    fields, w = gal.quadrature
    scale = case.wing.chord * lift_slope(case) * w
    virtual = fields["h"] + aerodynamic_offset(case) * fields["theta"]
    angle = fields["theta"] - math.tan(math.radians(case.wing.sweep)) * fields["dh"]
    return (virtual.T * scale) @ angle, virtual.T @ scale
