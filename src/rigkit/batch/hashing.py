"""What ``--resume`` compares: a content hash of a job's inputs and options, recorded beside its outputs.

A job that succeeded leaves ``OUTDIR/<id>/.rigkit-job.json`` (:data:`MARKER`),
written inside the job's staging folder before that folder is renamed into
place, so outputs and marker appear together. The marker holds the hash of
(rigkit's version, the job's arguments as the manifest gives them, and the
bytes of every input file; a folder input counts with every file under it, by
relative name). ``--resume`` skips a job whose marker has the same hash and
whose recorded files all still exist.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from rigkit import __version__

#: the marker file in each finished job's folder
MARKER = ".rigkit-job.json"

_CHUNK = 1 << 20


def _hash_file(h, path: Path) -> None:
    with open(path, "rb") as fh:
        while chunk := fh.read(_CHUNK):
            h.update(chunk)


def job_hash(args, inputs) -> str:
    """The hex SHA-256 of rigkit's version, a job's arguments and the content of its inputs.

    Parameters
    ----------
    args : sequence of str
        The job's arguments as the manifest gives them (``{out}`` unexpanded).
    inputs : sequence of str
        Files and folders the job reads; a missing one counts as missing.

    Returns
    -------
    str
    """
    h = hashlib.sha256()
    h.update(json.dumps({"rigkit": __version__, "args": list(args)}).encode())
    for name in inputs:
        p = Path(name)
        h.update(b"\0path\0" + os.fsencode(name))
        if p.is_dir():
            for f in sorted(q for q in p.rglob("*") if q.is_file()):
                h.update(b"\0file\0" + os.fsencode(f.relative_to(p).as_posix()))
                _hash_file(h, f)
        elif p.is_file():
            _hash_file(h, p)
        else:
            h.update(b"\0missing")
    return h.hexdigest()


def output_files(folder) -> list[str]:
    """The files under ``folder`` (relative POSIX names, sorted), the marker left out."""
    folder = Path(folder)
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file() and p.name != MARKER)


def read_marker(folder) -> dict | None:
    """The marker of a finished job's folder, or None if there is none (or it is unreadable)."""
    try:
        data = json.loads((Path(folder) / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def is_complete(folder, digest: str) -> dict | None:
    """The marker if the job in ``folder`` finished with inputs and options hashing to ``digest``, else None.

    Complete means: a marker with that hash, and every file it lists still there.
    """
    marker = read_marker(folder)
    if marker is None or marker.get("hash") != digest:
        return None
    files = marker.get("files")
    if not isinstance(files, list) or not all(isinstance(f, str) and (Path(folder) / f).is_file() for f in files):
        return None
    return marker
