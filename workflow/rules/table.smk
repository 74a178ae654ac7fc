rule table1:
    input:
        goland="results/table1_goland.nc",
        stand_in="results/table1_stand_in.nc",
    output:
        "reports/table1.md",
    log:
        "logs/table1.log",
    script:
        "../scripts/table1.py"
