"""Write the paper's Table 1 (Goland wing, tip-weight stand-in) as markdown."""

import logging
from pathlib import Path

import xarray as xr

from wingstore.table1 import table1_markdown

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
text = table1_markdown(xr.load_dataset(snakemake.input.goland),  # noqa: F821
                       xr.load_dataset(snakemake.input.stand_in))  # noqa: F821
out = Path(snakemake.output[0])  # noqa: F821
tmp = out.with_name(f".{out.name}.tmp")
tmp.write_text(text, encoding="utf-8")
tmp.replace(out)
logging.info("wrote %s", out)
