"""Helpers shared by the text readers."""

from __future__ import annotations

from pathlib import Path

from rigkit.core.errors import InputError

#: Refuse files larger than this (bytes) before reading them.
MAX_FILE_BYTES = 2 * 1024**3


def read_text(path) -> str:
    """Read a text file, with clear errors for missing, empty or huge files."""
    p = check_exists(path)
    size = p.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InputError(f"file is {size / 1e9:.1f} GB, larger than the {MAX_FILE_BYTES / 1e9:.0f} GB limit", p)
    try:
        return p.read_text(encoding="utf-8", errors="strict")
    except UnicodeDecodeError:
        return p.read_text(encoding="latin-1")


def check_exists(path) -> Path:
    p = Path(path)
    if not p.exists():
        raise InputError("file does not exist", p)
    if p.is_dir():
        raise InputError("is a directory, expected a file", p)
    if p.stat().st_size == 0:
        raise InputError("file is empty", p)
    return p
