# Chunk bookkeeping and the parameters the rules pass to their jobs.  The params are
# plain text (a study's canonical definition and its digest), so that Snakemake reruns
# exactly the jobs whose study definition changed (--rerun-triggers params).
import json
import re

from wingstore.study import IN_PROCESS_SECONDS


def study_names(several_chunks, quick=False):
    """A wildcard pattern matching the studies of several chunks, or those of one chunk
    that are quick, estimated to cost no more than a job's start-up (or not)."""
    names = [n for n in CONFIG.studies if (CONFIG.chunks(n) > 1) == several_chunks
             and (several_chunks or (CONFIG.studies[n].work <= IN_PROCESS_SECONDS) == quick)]
    return "|".join(map(re.escape, names)) or "(?!)"


def study_definition(wildcards):
    """The study's config as JSON (what its results depend on), for the rerun triggers."""
    return json.dumps(CONFIG.studies[wildcards.study].definition(), sort_keys=True)


def study_digest(wildcards):
    return CONFIG.studies[wildcards.study].digest


def solve(wildcards, params, output, log, whole):
    """The run: block of a solve job (a study's chunk, or with ``whole`` all of a study of
    one chunk, gathered): in a process forked for it (jobs.run_forked).  params.definition
    and params.digest are there for Snakemake's rerun triggers."""
    from wingstore.study.jobs import run_forked, solve_job

    failed_unless(run_forked(solve_job, CONFIG.studies[wildcards.study], params.points,
                             whole, output[0], log[0]))


def failed_unless(succeeded):
    """A run: block's end: a job that did not succeed has printed why, and fails here, in
    the workflow's code, so that Snakemake's account of the failure (SpawnedJobError: the
    job has said why) names the workflow's lines, not the package's."""
    from snakemake.exceptions import SpawnedJobError

    if not succeeded:
        raise SpawnedJobError()


#: The params of a study of one chunk, solved and gathered by one job.
WHOLE_STUDY = dict(definition=study_definition, digest=study_digest,
                   points=lambda wildcards: [0, CONFIG.studies[wildcards.study].size])


def chunk_files(wildcards):
    """Named input function: every chunk of a study."""
    return expand("results/{study}/chunk-{chunk:04d}.nc", study=wildcards.study,
                  chunk=range(CONFIG.chunks(wildcards.study)))


def chunk_range(wildcards):
    size = CONFIG.chunk_size_of(wildcards.study)
    start = int(wildcards.chunk) * size
    return [start, min(start + size, CONFIG.studies[wildcards.study].size)]


#: Priority of the jobs run in Snakemake's process (run: blocks): above every solve job's,
#: so that each starts as soon as its input is ready and they fill in beside the solves
#: instead of queueing up at the end, where they run one at a time (run_in_process) on one
#: of the cores.  Their resource in_process, which workflow/run and profiles/slurm limit to
#: 1, keeps a second one from taking a core only to wait for the first.
IN_PROCESS_PRIORITY = 1e9


def solve_priority(wildcards):
    """A solve job's estimated work, s (Study.work): the longest start first, so that the
    last to finish are short (longest-processing-time-first scheduling)."""
    study = CONFIG.studies[wildcards.study]
    if "chunk" not in wildcards.keys():
        return study.work
    start, stop = chunk_range(wildcards)
    return study.work * (stop - start) / study.size


def plot_studies(wildcards):
    """Named input function: the gathered studies a plot reads."""
    names = {layer["study"] for layer in CONFIG.plots[wildcards.plot]["layers"]}
    names |= {layer["end_at"] for layer in CONFIG.plots[wildcards.plot]["layers"]
              if "end_at" in layer}
    return {name: f"results/{name}.nc" for name in sorted(names)}


def digests(names):
    return {name: CONFIG.studies[name].digest for name in names}
