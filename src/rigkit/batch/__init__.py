"""``rigkit batch``: run many single commands (skin, field, face, sketch) as one job each, on dask.distributed.

- :mod:`~rigkit.batch.manifest`: the TOML manifest (``[[job]]`` with ``id`` and
  ``args``), checked before anything runs, and each job's paths made absolute;
- :mod:`~rigkit.batch.hashing`: the content hash and the marker ``--resume`` compares;
- :mod:`~rigkit.batch.job`: one job on a worker, into a staging folder renamed on success;
- :mod:`~rigkit.batch.summary`: the records, ``SUMMARY.json`` and the table;
- :mod:`~rigkit.batch.runner`: the cluster (local, or a scheduler's address), submission, retries, progress.

The package runs commands given to it as an entry point ``entry(argv) -> int``
(:func:`rigkit.cli.batch.run_command`), so it sits below :mod:`rigkit.cli`
and knows no system. See ``docs/batch.md``.
"""

from rigkit.batch.job import JobRecord, run_job
from rigkit.batch.manifest import Job, JobSpec, plan_jobs, read_manifest
from rigkit.batch.runner import run_batch
from rigkit.batch.summary import BatchResult

__all__ = ["BatchResult", "Job", "JobRecord", "JobSpec", "plan_jobs", "read_manifest", "run_batch", "run_job"]
