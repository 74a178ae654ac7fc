# Stage 1: solve each chunk of a study's points (a process each, forked from one that has
# imported the solvers: they run in parallel and go to the cluster), then gather the chunks
# into one dataset.  A study of one chunk is solved and written by one job (half the jobs,
# and Snakemake's cost is per job); a quick one, estimated to cost less than such a job's
# start-up (Study.work), in Snakemake's own process, as the light jobs are.  The longest
# jobs are started first (solve_priority).
rule solve_chunk:
    output:
        "results/{study}/chunk-{chunk}.nc",
    log:
        "logs/solve/{study}/chunk-{chunk}.log",
    wildcard_constraints:
        study=study_names(several_chunks=True),
    priority: solve_priority
    params:
        definition=study_definition,
        digest=study_digest,
        points=chunk_range,
    run:
        solve(wildcards, params, output, log, whole=False)


rule solve_study:
    output:
        "results/{study}.nc",
    log:
        "logs/solve/{study}.log",
    wildcard_constraints:
        study=study_names(several_chunks=False),
    priority: solve_priority
    params:
        **WHOLE_STUDY,
    run:
        solve(wildcards, params, output, log, whole=True)


rule solve_quick:
    output:
        "results/{study}.nc",
    log:
        "logs/solve/{study}.log",
    wildcard_constraints:
        study=study_names(several_chunks=False, quick=True),
    params:
        **WHOLE_STUDY,
    priority: IN_PROCESS_PRIORITY
    resources:
        in_process=1,
    run:
        from wingstore.study.jobs import run_in_process, solve_job

        failed_unless(run_in_process(solve_job, CONFIG.studies[wildcards.study],
                                     params.points, True, output[0], log[0]))


rule gather:
    input:
        chunk_files,
    output:
        "results/{study}.nc",
    log:
        "logs/gather/{study}.log",
    wildcard_constraints:
        study=study_names(several_chunks=True),
    params:
        definition=study_definition,
        digest=study_digest,
    priority: IN_PROCESS_PRIORITY
    resources:
        in_process=1,
    run:
        from wingstore.study.jobs import gather_job, run_in_process

        failed_unless(run_in_process(gather_job, wildcards.study, params.definition,
                                     params.digest, list(input), output[0], log[0]))
