"""Gather a study's chunks into one labelled Dataset (temporary name, then rename)."""

import logging
from pathlib import Path

import xarray as xr

from wingstore.study import gather

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
study = snakemake.params.study  # noqa: F821
chunks = [xr.load_dataset(path) for path in snakemake.input]  # noqa: F821
logging.info("study %s: %d chunks", study.name, len(chunks))
out = Path(snakemake.output[0])  # noqa: F821
tmp = out.with_name(f".{out.name}.tmp")
gather(study, chunks).to_netcdf(tmp)
tmp.replace(out)
