"""``rigkit serve``: the web modeling studio (an ASGI app and the built front end it serves).

:func:`rigkit.web.server.create_app` builds the app; :mod:`rigkit.web.studio`
turns validated JSON requests into calls of the sketch library's
:class:`~rigkit.sketch.model.RiggedModel` and its state into compact JSON.
The front end's source is ``web/`` at the repository root; ``npm run build``
there writes the bundle into ``static/`` beside this file.
"""

from __future__ import annotations

from pathlib import Path

#: where ``npm run build`` (in ``web/``) writes the front end
STATIC_DIR = Path(__file__).resolve().parent / "static"
