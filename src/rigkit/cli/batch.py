"""``rigkit batch``: run a manifest of skin / field / face / sketch jobs on dask.distributed.

Each job is the single command, run in-process on a worker through
:func:`run_command` (the same parser and dispatch as ``rigkit CMD``), so its
outputs and its one-line error are the single command's.
"""

from __future__ import annotations

import sys
from pathlib import Path

from rigkit.batch import plan_jobs, read_manifest, run_batch
from rigkit.cli import face, field, sketch, skin
from rigkit.cli.common import add_parser, build_parser, check_output_folder, dispatch, write_json
from rigkit.core.errors import InputError

#: the commands a job may run
JOB_COMMANDS = (skin, field, face, sketch)

EPILOG = """\
manifest (TOML; relative paths are relative to the manifest's folder, {out} is the job's folder):
  [[job]]
  id = "arm-heat"
  args = ["skin", "arm.obj", "arm.tgf", "-o", "{out}/arm.glb", "--skinning", "heat", "--json", "{out}/stats.json"]
exit status: 0 every job ok or skipped, 1 some job failed, 2 bad manifest or options
"""


def job_parser():
    """The parser of the commands a job may run (the same sub-parsers as ``rigkit``'s)."""
    return build_parser(JOB_COMMANDS)


def run_command(argv) -> int:
    """Run one job's command in this process, as ``rigkit CMD ...`` would; returns its exit status."""
    return dispatch(job_parser(), list(argv))


def register(sub):
    p = add_parser(
        sub,
        "batch",
        "Run a manifest of skin, field, face and sketch jobs on dask.distributed: a local cluster (one worker "
        "process per core) or a running dask scheduler; retries, --resume, a summary.",
        "rigkit batch examples/batch/manifest.toml -o out/batch --workers 2 --json out/batch/summary.json",
    )
    p.epilog = EPILOG + "\n" + p.epilog
    p.add_argument("manifest", help="the jobs (TOML, one [[job]] table each with id and args; see docs/batch.md)")
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="output folder: OUTDIR/<id>/ per job")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="tcp://HOST:PORT of a running dask scheduler (default: start a local cluster)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="local cluster: worker processes, one thread each (default: one per available core)")
    p.add_argument("--retries", type=int, default=2, metavar="K",
                   help="times a job is run again after its worker died (default: 2)")
    p.add_argument("--resume", action="store_true",
                   help="skip jobs whose outputs exist and whose inputs and options are unchanged")
    p.add_argument("--json", metavar="SUMMARY.json", help="write the summary")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be at least 1, got {args.workers}", "--workers")
    if args.retries < 0:
        raise InputError(f"--retries must be at least 0, got {args.retries}", "--retries")
    if args.scheduler and args.workers is not None:
        raise InputError("--workers is for the local cluster: a scheduler's workers are its own", "--workers")
    check_output_folder(args.output)
    manifest = Path(args.manifest)
    parser = job_parser()
    jobs = read_manifest(manifest, [m.__name__.rsplit(".", 1)[-1] for m in JOB_COMMANDS])
    specs = plan_jobs(jobs, parser, manifest.parent, str(manifest))

    def progress(message: str) -> None:
        if not args.quiet:
            print(f"batch: {message}", file=sys.stderr, flush=True)

    result = run_batch(specs, args.output, run_command, scheduler=args.scheduler, workers=args.workers,
                       retries=args.retries, resume=args.resume, progress=progress)
    if args.json:
        write_json(args.json, result.to_dict())
    if not args.quiet:
        print(result.table())
    return result.exit_status
