# This workflow's own Snakemake profile: Snakemake applies it to every run started in this
# folder (also beside --profile profiles/slurm, which it overrides key by key), unless
# --workflow-profile none.  Each key is a long command-line option without its leading
# "--"; the same option on the command line wins.
#
# Every job is a run: block (workflow/rules): in threads of Snakemake's own process, not
# one more Snakemake started for each job (the Snakefile says why).
force-use-threads: true
# The light jobs run in that process one at a time: a second would hold a core only to
# wait for the first (workflow/rules/common.smk, IN_PROCESS_PRIORITY).  A --resources of
# your own replaces this list: name in_process=1 in it too (workflow/run does).
resources:
  - in_process=1
