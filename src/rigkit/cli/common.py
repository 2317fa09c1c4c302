"""Small helpers shared by the command modules: progress, JSON stats, examples in --help."""

from __future__ import annotations

import argparse
import json
import sys
import time
from contextlib import contextmanager

import numpy as np

from rigkit.io.atomic import write_text_atomic


def add_parser(sub, name: str, help: str, example: str) -> argparse.ArgumentParser:
    """A sub-parser whose ``--help`` ends with a real example."""
    p = sub.add_parser(
        name,
        help=help,
        description=help,
        epilog=f"example:\n  {example}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--quiet", action="store_true", help="no progress output")
    return p


def check_output_folder(path) -> None:
    """Refuse an output folder path that names an existing file."""
    from pathlib import Path

    from rigkit.core.errors import InputError

    if Path(path).exists() and not Path(path).is_dir():
        raise InputError("output exists and is not a folder", path)


class Progress:
    """Stage-by-stage progress on stderr (a tqdm bar over the stages)."""

    def __init__(self, stages: list[str] | int, quiet: bool = False, desc: str = "rigkit"):
        from tqdm import tqdm

        total = stages if isinstance(stages, int) else len(stages)
        self.bar = tqdm(total=total, desc=desc, disable=quiet or None, file=sys.stderr, leave=False,
                        bar_format="{desc}: {percentage:3.0f}%|{bar:20}| {n_fmt}/{total_fmt} {postfix}")
        self.times: dict[str, float] = {}

    @contextmanager
    def stage(self, name: str):
        self.bar.set_postfix_str(name)
        t = time.perf_counter()
        try:
            yield
        finally:
            self.times[name] = time.perf_counter() - t
            self.bar.update(1)

    def close(self):
        self.bar.close()


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x


def write_json(path, data: dict) -> None:
    """Write ``data`` as indented JSON, atomically (numpy values converted)."""
    write_text_atomic(path, json.dumps(_jsonable(data), indent=2) + "\n")
