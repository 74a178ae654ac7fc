"""Render one of the paper's figures from its gathered studies (PNG and PDF)."""

import logging
from pathlib import Path

import xarray as xr

from wingstore.figures import render, save

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
figure = snakemake.wildcards.figure  # noqa: F821
data = {name: xr.load_dataset(path) for name, path in snakemake.input.items()}  # noqa: F821
logging.info("figure %s from %s", figure, ", ".join(data))
stem = Path(snakemake.output.png).with_suffix("")  # noqa: F821
save(render(figure, data, snakemake.params.caption), stem)  # noqa: F821
