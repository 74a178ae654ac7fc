rule report:
    input:
        figures=expand("reports/figures/{figure}.png", figure=list(config["figures"])),
        table1="reports/table1.md",
        studies=expand("results/{study}.nc", study=list(STUDIES)),
    output:
        "reports/index.html",
    log:
        "logs/report.log",
    params:
        captions={name: spec["caption"] for name, spec in config["figures"].items()},
    script:
        "../scripts/report.py"
