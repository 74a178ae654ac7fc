"""Write reports/index.html: figures with captions, Table 1, the paper checks, point status."""

import logging
from pathlib import Path

import xarray as xr

from wingstore.paper_checks import check_all
from wingstore.report import report_html

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
out = Path(snakemake.output[0])  # noqa: F821
figures = {Path(p).stem: str(Path(p).relative_to(out.parent))
           for p in snakemake.input.figures}  # noqa: F821
studies = {Path(p).stem: xr.load_dataset(p) for p in snakemake.input.studies}  # noqa: F821
checks = check_all(studies)
text = report_html(figures, snakemake.params.captions,  # noqa: F821
                   Path(snakemake.input.table1).read_text(encoding="utf-8"),  # noqa: F821
                   studies, checks)
tmp = out.with_name(f".{out.name}.tmp")
tmp.write_text(text, encoding="utf-8")
tmp.replace(out)
logging.info("wrote %s with %d figures; %d of %d paper checks agree", out, len(figures),
             sum(c.agrees for c in checks), len(checks))
