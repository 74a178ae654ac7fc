# Stage 2: figures (config plots), Table 1 and the report, from the gathered studies, in
# threads of Snakemake's process (the Snakefile).
rule figure:
    input:
        unpack(plot_studies),
    output:
        png="reports/figures/{plot}.png",
        pdf="reports/figures/{plot}.pdf",
    log:
        "logs/figure/{plot}.log",
    params:
        spec=lambda wildcards: json.dumps(CONFIG.plots[wildcards.plot], sort_keys=True),
        digests=lambda wildcards: digests(plot_studies(wildcards)),
    priority: IN_PROCESS_PRIORITY
    resources:
        in_process=1,
    run:
        from wingstore.study.jobs import figure_job, run_in_process

        failed_unless(run_in_process(figure_job, wildcards.plot, params.spec,
                                     dict(input.items()), params.digests, output.png,
                                     log[0]))


rule table1:
    input:
        **{role: f"results/{name}.nc" for role, name in CONFIG.table1.items()},
    output:
        "reports/table1.md",
    log:
        "logs/table1.log",
    params:
        roles=CONFIG.table1,
        digests=digests(CONFIG.table1.values()),
    priority: IN_PROCESS_PRIORITY
    resources:
        in_process=1,
    run:
        from wingstore.study.jobs import run_in_process, table1_job

        failed_unless(run_in_process(table1_job, params.roles, dict(input.items()),
                                     params.digests, output[0], log[0]))


rule report:
    input:
        figures=expand("reports/figures/{plot}.png", plot=list(CONFIG.plots)),
        table1=["reports/table1.md"] if CONFIG.table1 else [],
        studies=expand("results/{study}.nc", study=list(CONFIG.studies)),
    output:
        page="reports/index.html",
        summary="reports/summary.txt",
    log:
        "logs/report.log",
    params:
        plots=json.dumps(CONFIG.plots, sort_keys=True),
        digests=digests(CONFIG.studies),
    priority: IN_PROCESS_PRIORITY
    resources:
        in_process=1,
    run:
        from wingstore.study.jobs import report_job, run_in_process

        failed_unless(run_in_process(report_job, params.plots, list(input.figures),
                                     list(input.table1), list(input.studies), params.digests,
                                     output.page, output.summary, log[0]))
