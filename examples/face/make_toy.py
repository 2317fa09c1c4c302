"""Write a tiny face-rig example (toy generic rig, a synthetic actor and 8 scans) for ``rigkit face``.

The data is made by :func:`rigkit.datasets.face.write_toy_face` (``rigkit demo`` runs the same). Usage::

    python examples/face/make_toy.py /tmp/toyface
    rigkit face --generic /tmp/toyface/generic --target /tmp/toyface/actor.obj \\
        --samples /tmp/toyface/scans -o /tmp/toyface/out --json /tmp/toyface/stats.json
"""

import sys

from rigkit.datasets.face import write_toy_face

if __name__ == "__main__":
    print(f"wrote {write_toy_face(sys.argv[1] if len(sys.argv) > 1 else 'toyface')}")
