rule figure:
    input:
        unpack(figure_studies),
    output:
        png="reports/figures/{figure}.png",
        pdf="reports/figures/{figure}.pdf",
    log:
        "logs/figure/{figure}.log",
    params:
        caption=lambda wildcards: config["figures"][wildcards.figure]["caption"],
    script:
        "../scripts/plot_figure.py"
