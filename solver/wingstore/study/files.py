"""Result files: written atomically, read back only if they are whole and belong to the
study (and the definition) they are read for.

A chunk or a gathered dataset carries its study's name and digest (the SHA-256 of its
canonical definition, :attr:`wingstore.study.Study.digest`).  A file of another study, of
an earlier definition, or one cut short (a full disk, a killed job) is never used: a
corrupt file is deleted so that the next run recomputes it, and the message says so.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # imported where files are read: checking a config needs no xarray
    import xarray as xr

from .. import __version__
from ..case import CaseError

__all__ = ["REFERENCES", "cf_attrs", "read_result", "to_netcdf", "write_result", "write_text"]


#: Whom the data of every file cite (CF global attribute ``references``).
REFERENCES = ("Gern, F. H. and Librescu, L., Static and Dynamic Aeroelasticity of Advanced "
              "Aircraft Wings Carrying External Stores, AIAA Journal 36(7), 1998, "
              "pp. 1121-1129")


def cf_attrs(title: str, comment: str) -> dict[str, str]:
    """The CF global attributes of every file wingstore writes (CF 2.6.2)."""
    return {"title": title, "institution": "wingstore (open-source)",
            "source": f"wingstore {__version__}",
            "history": f"computed by wingstore {__version__} (deterministic: no dates)",
            "references": REFERENCES, "comment": comment, "Conventions": "CF-1.8"}


def to_netcdf(ds: xr.Dataset, path: str | Path) -> None:
    """``ds`` as a CF netCDF file.  Text goes as character arrays (CF 2.2: netCDF-4
    variable-length strings are not CF); a text axis (strip_theory) is then
    two-dimensional, no CF coordinate variable, so the variables along it name it as an
    auxiliary coordinate (CF 5)."""
    encoding = {name: {"dtype": "S1"} for name, var in ds.variables.items()
                if var.dtype.kind in "OUS"}
    text_axes = [d for d in ds.dims if d in encoding]
    ds = ds.copy()
    for var in ds.data_vars.values():
        along = [d for d in text_axes if d in var.dims]
        if along:
            var.encoding["coordinates"] = " ".join(along)
    ds.to_netcdf(path, encoding=encoding)


def write_result(ds: xr.Dataset, path: str | Path) -> None:
    """Write ``ds`` to ``path`` through a temporary name in the same folder, then rename:
    a reader sees the old file or the whole new one, never a part.  A failure (a full or
    read-only disk) leaves no temporary file and is one line naming the file."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        to_netcdf(ds, tmp)
        os.replace(tmp, path)
    # The netCDF library reports a full disk as "NetCDF: HDF error" (RuntimeError)
    except (OSError, RuntimeError) as exc:
        raise CaseError(f"{path}: cannot write ({_reason(exc, path)})") from None
    finally:
        tmp.unlink(missing_ok=True)


def _reason(exc: Exception, path: Path) -> str:
    """Why a write failed, with the free space of the disk (the usual cause)."""
    reason = getattr(exc, "strerror", None) or " ".join(str(exc).split()) or type(exc).__name__
    try:
        free = shutil.disk_usage(path.parent).free
    except OSError:
        return reason
    return f"{reason}; {free} bytes free on its disk"


def read_result(path: str | Path, study: str, digest: str) -> xr.Dataset:
    """The dataset of ``path``, loaded, if it is the study ``study`` with definition
    ``digest``; otherwise a one-line CaseError (a corrupt file is deleted first)."""
    import xarray as xr

    path = Path(path)
    try:
        ds = xr.load_dataset(path)
    except (OSError, ValueError, RuntimeError, KeyError) as exc:
        path.unlink(missing_ok=True)
        raise CaseError(f"{path}: not a readable result file ({type(exc).__name__}); "
                        "deleted it, run again to recompute it") from None
    name, got = ds.attrs.get("study_name"), ds.attrs.get("study_digest")
    if (name, got) != (study, digest):
        path.unlink()
        what = (f"study {name!r}" if name != study else "an earlier definition of it"
                ) if name else "no wingstore study"
        raise CaseError(f"{path}: holds {what}, not study {study!r} as this config defines "
                        "it; deleted it, run again to recompute it")
    return ds


def write_text(text: str, path: str | Path) -> None:
    """Write a text file atomically (temporary name in the folder, then rename)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    except OSError as exc:
        raise CaseError(f"{path}: cannot write ({_reason(exc, path)})") from None
    finally:
        tmp.unlink(missing_ok=True)
