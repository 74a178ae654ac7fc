"""Parametric studies: declarative sweeps over case keys, run point by point and gathered
into labelled datasets (the pipeline's machinery; the physics is in the modules above)."""

from .analyses import ANALYSES, STATUS
from .sweep import IN_PROCESS_SECONDS, Study, dim_name, gather, mode_branch

__all__ = ["ANALYSES", "IN_PROCESS_SECONDS", "STATUS", "Study", "dim_name", "gather", "mode_branch"]
