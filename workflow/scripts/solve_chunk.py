"""Solve one chunk of a study's points and write it (temporary name, then rename)."""

import logging
from pathlib import Path

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
study, start, stop = (snakemake.params.study, snakemake.params.start,  # noqa: F821
                      snakemake.params.stop)  # noqa: F821
logging.info("study %s: points %d to %d", study.name, start, stop)
out = Path(snakemake.output[0])  # noqa: F821
tmp = out.with_name(f".{out.name}.tmp")
study.run(start, stop).to_netcdf(tmp)
tmp.replace(out)
