# Snakemake profile for a Slurm cluster: `snakemake --profile profiles/slurm`
# (docs/cluster.md).  Executor: snakemake-executor-plugin-slurm, pinned in constraints.txt
# (2.8.0); the option names below are that version's.  Each key is a long command-line
# option without its leading "--"; the same option on the command line wins.
executor: slurm

# At most this many Slurm jobs queued or running at once (each a batch of solve chunks).
jobs: 100

# --- site settings -------------------------------------------------------------------
# Uncomment and fill in under default-resources below (or give them on the command line:
# --default-resources slurm_account=... slurm_partition=...):
#   slurm_account:   the account to charge (sbatch -A).  Left out, the plugin guesses it
#                    from sacct and otherwise submits without one.
#   slurm_partition: the partition (sbatch -p).  Left out, Slurm's default partition.
# A different partition for the solves alone: under set-resources, solve_chunk:
# slurm_partition: short.

# --- resources -----------------------------------------------------------------------
# mem_mb is per Slurm job (sbatch --mem), runtime in minutes (sbatch -t); cpus are the
# rule's threads (sbatch --cpus-per-task, set-threads below).  Every rule is
# single-threaded; the jobs inherit the submitting shell's environment (sbatch
# --export=ALL), so export OPENBLAS_NUM_THREADS=1 there (docs/cluster.md).
default-resources:
  mem_mb: 1000
  runtime: 15
  # slurm_account: "my_account"
  # slurm_partition: "my_partition"
set-threads:
  solve_chunk: 1
  solve_study: 1
  solve_quick: 1
  gather: 1
  figure: 1
  table1: 1
  report: 1
set-resources:
  # One chunk is chunk_size points (config.yaml: 200).  The slowest points, flutter and vg,
  # take about 0.025 and 0.04 s each in a chunk on one core here (docs/scaling.md), so
  # such a chunk runs in seconds; 30 minutes leaves room for slower nodes and chunks of
  # thousands of points (runtime >= 2 x chunk_size x seconds per point).  Memory: the job
  # step's Snakemake (0.21 GB) plus the step that solves a chunk (Snakemake and the
  # solver, 0.35 GB) peaked at 0.56 GB per job in make test-cluster; 1.5 GB leaves a margin.
  solve_chunk:
    mem_mb: 1500
    runtime: 30
  solve_study:  # a study of one chunk, solved and gathered by one job
    mem_mb: 1500
    runtime: 30
  # The rules below are localrules (the Snakefile): they run on the submitting host, and
  # these values matter only if one of them is ever taken out of localrules.  gather
  # holds a whole study in memory (a few times its results/<study>.nc).
  solve_quick:  # a study of one chunk of a quick analysis (no speed march)
    mem_mb: 1500
    runtime: 30
  gather:
    mem_mb: 4000
    runtime: 30
  figure:
    mem_mb: 2000
    runtime: 10
  table1:
    mem_mb: 1000
    runtime: 5
  report:
    mem_mb: 1000
    runtime: 5
  # all: a target rule without a command; Snakemake never submits it.

# Cores of the submitting host for the local rules (gather, figure, table1, report).
local-cores: 2
# They run in the submitting Snakemake's process, one at a time: a second would hold one of
# those cores only to wait for the first (workflow/rules/common.smk, IN_PROCESS_PRIORITY).
resources:
  - in_process=1

# --- batching: job groups ----------------------------------------------------------
# A solve chunk takes seconds to a minute (docs/scaling.md), while every Slurm job costs a
# trip through the queue plus Snakemake start-ups: the job step re-reads the Snakefile and
# validates every study before it runs anything.  So the chunks go to Slurm in batches:
# every solve_chunk job belongs to group "solve", and one group job takes up to 8 of them
# (group-components): the 23 chunks of config/ci.yaml are 3 Slurm jobs (a dry run with
# this profile prints one "Group job solve" per Slurm job).  Plugin 2.8.0 runs the jobs
# of a group one after another inside its allocation (its job step runs with --jobs 1),
# so a group needs one CPU: `cores: 1`
# makes Snakemake's group-resource calculation ask for 1 CPU, one chunk's memory and
# 8 x 30 min (not 8 CPUs of which 7 would sit idle).  `cores` bounds group jobs only; how
# many Slurm jobs run at once is `jobs` above.  Tune group-components together with
# chunk_size (docs/scaling.md): about as many group jobs as the cores you may use.
# Not job arrays (slurm-array-jobs: solve_chunk): an array is one sbatch call, but each of
# its tasks is still a separate job with the full start-up, and the plugin holds an array
# back until every chunk of the rule is ready.  In make test-cluster an array task took
# 14-17 s for a chunk that a group job runs in 4-6 s.  Arrays pay off only when each
# chunk runs for many minutes; then drop groups, group-components and cores and set
# `slurm-array-jobs: solve_chunk`.
groups:
  solve_chunk: solve
  solve_study: solve
group-components:
  solve: 8
cores: 1

# --- logs ------------------------------------------------------------------------------
# Every rule writes its own log (logs/<rule>/...).  Slurm's output of every job goes to
# logs/slurm/<group_solve... or rule_...>/<jobid>.log, kept when the job succeeds too.
slurm-logdir: logs/slurm
slurm-keep-successful-logs: true

# --- job status ----------------------------------------------------------------------
# squeue, not sacct: works on clusters without accounting (no slurmdbd).  squeue shows a
# finished job only for MinJobAge seconds (slurm.conf; `scontrol show config | grep
# MinJobAge`), and the plugin needs MinJobAge >= 3 x slurm-init-seconds-before-status-checks
# (3 x 40 s = 120 s) or it falls back to sacct.  Clusters with accounting can use sacct
# (the plugin's default there), which also tells why a job failed.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 40

# --- shared file system --------------------------------------------------------------
# A compute node's output may appear on the submitting host a little later (NFS).
latency-wait: 60
# A failed job is submitted once more (a node failure, a time limit; a real error fails
# twice).  A run cut off half-way redoes its incomplete jobs when started again.
retries: 1
rerun-incomplete: true
