"""A batch's result: one record per job, the totals, ``to_dict()`` for ``SUMMARY.json`` and a table for people."""

from __future__ import annotations

from dataclasses import dataclass, field

from rigkit.batch.job import STATUSES, JobRecord


def _short(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def stats_line(stats: dict | None, width: int = 70) -> str:
    """The scalar statistics of a job as ``key=value`` pairs (timings left out), cut to ``width`` characters."""
    if not stats:
        return ""
    parts = [f"{k}={_short(v)}" for k, v in stats.items()
             if isinstance(v, (int, float, str)) and not isinstance(v, bool) and not k.startswith("time")]
    text = " ".join(parts)
    return text if len(text) <= width else text[: width - 3] + "..."


@dataclass
class BatchResult:
    """What became of a batch.

    Attributes
    ----------
    jobs : list of JobRecord
        In the manifest's order.
    seconds : float
        Wall-clock time of the whole batch (cluster start included).
    startup_s : float
        Time to start (or reach) the cluster.
    workers : int
        Worker threads the cluster had when the jobs were submitted (0 if nothing ran).
    dashboard : str or None
        The dask dashboard's address, when there was one.
    timings : dict
        Seconds per stage (``hash inputs``, ``start cluster``, ``run jobs``, ``total``).
    """

    jobs: list[JobRecord]
    seconds: float = 0.0
    startup_s: float = 0.0
    workers: int = 0
    dashboard: str | None = None
    timings: dict = field(default_factory=dict)

    @property
    def counts(self) -> dict:
        """``{"ok": n, "failed": n, "skipped": n}``."""
        return {s: sum(j.status == s for j in self.jobs) for s in STATUSES}

    @property
    def exit_status(self) -> int:
        """0 if every job succeeded or was skipped, 1 if some job failed."""
        return 1 if self.counts["failed"] else 0

    def to_dict(self) -> dict:
        """``{"jobs": [...], "ok", "failed", "skipped", "seconds", ...}``: the ``--json`` summary."""
        return {"jobs": [j.to_dict() for j in self.jobs], **self.counts, "seconds": self.seconds,
                "startup_s": self.startup_s, "workers": self.workers, "dashboard": self.dashboard,
                "timings": self.timings}

    def table(self) -> str:
        """One row per job (status, time, attempts, its statistics or its error line), then the totals."""
        wid = max([len(j.id) for j in self.jobs] + [2])
        rows = [f"{'id':<{wid}}  {'status':<7} {'time':>8}  details"]
        for j in self.jobs:
            detail = j.error if j.status == "failed" else stats_line(j.stats)
            if j.attempts > 1:
                detail = f"[{j.attempts} attempts] {detail}"
            rows.append(f"{j.id:<{wid}}  {j.status:<7} {j.seconds:>7.2f}s  {detail}".rstrip())
        c = self.counts
        rows.append(f"{len(self.jobs)} jobs: {c['ok']} ok, {c['failed']} failed, {c['skipped']} skipped "
                    f"in {self.seconds:.1f} s on {self.workers} worker thread(s)")
        return "\n".join(rows)
