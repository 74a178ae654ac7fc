rule gather:
    input:
        chunk_files,
    output:
        "results/{study}.nc",
    log:
        "logs/gather/{study}.log",
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    script:
        "../scripts/gather.py"
