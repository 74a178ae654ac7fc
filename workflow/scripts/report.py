"""Write reports/index.html: every figure with its caption, and Table 1."""

import logging
from pathlib import Path

from wingstore.report import report_html

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
out = Path(snakemake.output[0])  # noqa: F821
figures = {Path(p).stem: str(Path(p).relative_to(out.parent))
           for p in snakemake.input.figures}  # noqa: F821
text = report_html(figures, snakemake.params.captions,  # noqa: F821
                   Path(snakemake.input.table1).read_text(encoding="utf-8"))  # noqa: F821
tmp = out.with_name(f".{out.name}.tmp")
tmp.write_text(text, encoding="utf-8")
tmp.replace(out)
logging.info("wrote %s with %d figures", out, len(figures))
