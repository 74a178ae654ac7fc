rule solve_chunk:
    output:
        "results/{study}/chunk-{chunk}.nc",
    log:
        "logs/solve/{study}/chunk-{chunk}.log",
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
        start=lambda wildcards: int(wildcards.chunk) * chunk_size(wildcards.study),
        stop=lambda wildcards: min((int(wildcards.chunk) + 1) * chunk_size(wildcards.study),
                                   STUDIES[wildcards.study].size),
    script:
        "../scripts/solve_chunk.py"
