"""Run the Khronos glTF validator (npm ``gltf-validator``) from Python tests.

``validate_glb(path)`` runs ``node tests/tools/validate_gltf.mjs path`` and
returns the validator's report for that file: the validator's own dict
(``uri``, ``validatorVersion``, ``issues`` with ``numErrors`` ... and
``messages``, ``info``) with these keys added at the top level:

``numErrors``, ``numWarnings``, ``numInfos``, ``numHints`` : int
    Issue counts.
``messages`` : list of dict
    Every issue (``code``, ``message``, ``severity`` 0=error 1=warning
    2=info 3=hint, ``pointer``).
``errors``, ``warnings`` : list of str
    ``"CODE pointer: message"`` lines for the errors / warnings, for
    readable assertion messages.
``info`` : dict
    The validator's summary (``hasSkins``, ``hasMorphTargets``,
    ``totalVertexCount``, ``maxInfluences``, ...), may be empty.
``report`` : dict
    The full, unmodified validator report.

Nothing is skipped: if Node.js or the npm package is missing,
:func:`validate_glb` raises ``RuntimeError`` with a message saying how to
install them (CI installs both, through ``make test``).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tests" / "tools" / "validate_gltf.mjs"
VALIDATOR_DIR = ROOT / "node_modules" / "gltf-validator"


def require_validator() -> str:
    """Path of the ``node`` binary; ``RuntimeError`` saying how to install what is missing."""
    return _node()


def _node() -> str:
    node = shutil.which("node") or shutil.which("nodejs")
    if node is None:
        raise RuntimeError(
            "Node.js is not installed, so the glTF validator cannot run: "
            "`apt-get install nodejs npm` then `npm install` in the repository root (or `make test`)"
        )
    if not VALIDATOR_DIR.is_dir():
        raise RuntimeError(
            f"npm package gltf-validator not found at {VALIDATOR_DIR}: run `npm install` in {ROOT} (or `make test`)"
        )
    return node


def _line(m: dict) -> str:
    return f"{m.get('code')} {m.get('pointer', '')}: {m.get('message')}"


def validate_glb(path, timeout: float = 120.0) -> dict:
    """Validate one ``.glb`` (or ``.gltf``) file; return its report (see module doc)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no glTF file to validate at {path}")
    proc = subprocess.run(
        [_node(), str(SCRIPT), str(path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    if proc.returncode not in (0, 1):
        raise RuntimeError(f"glTF validator failed (exit {proc.returncode}): {proc.stderr.strip()}")
    try:
        (report,) = json.loads(proc.stdout)
    except (ValueError, TypeError) as exc:
        raise RuntimeError(f"glTF validator printed no JSON report ({exc}); stderr: {proc.stderr.strip()}") from None
    issues = report.get("issues", {})
    messages = list(issues.get("messages", []))
    return {
        **report,  # the validator's own keys: uri, validatorVersion, issues, info, ...
        "numErrors": int(issues.get("numErrors", 0)),
        "numWarnings": int(issues.get("numWarnings", 0)),
        "numInfos": int(issues.get("numInfos", 0)),
        "numHints": int(issues.get("numHints", 0)),
        "messages": messages,
        "errors": [_line(m) for m in messages if m.get("severity") == 0],
        "warnings": [_line(m) for m in messages if m.get("severity") == 1],
        "info": report.get("info", {}),
        "report": report,
    }
