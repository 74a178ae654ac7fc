rule solve_chunk:
    output:
        "results/{study}/chunk-{chunk}.nc",
    log:
        "logs/solve/{study}/chunk-{chunk}.log",
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
        start=lambda wildcards: int(wildcards.chunk) * config["chunk_size"],
        stop=lambda wildcards: min((int(wildcards.chunk) + 1) * config["chunk_size"],
                                   STUDIES[wildcards.study].size),
    script:
        "../scripts/solve_chunk.py"
