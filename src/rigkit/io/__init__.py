"""File formats: meshes (OBJ/OFF/PLY/STL/MEDIT), TGF rigs, DMAT matrices, glTF.

The names below load on first use (:func:`rigkit.core.lazy.lazy_exports`), so
importing one reader or :mod:`rigkit.io.atomic` does not load every format.
"""

from rigkit.core.lazy import lazy_exports

_EXPORTS = {
    "atomic_write": "rigkit.io.atomic",
    "read_dmat": "rigkit.io.dmat",
    "write_dmat": "rigkit.io.dmat",
    "read_mesh": "rigkit.io.meshes",
    "write_mesh": "rigkit.io.meshes",
    "read_medit": "rigkit.io.meshes",
    "write_medit": "rigkit.io.meshes",
    "read_tgf": "rigkit.io.tgf",
    "write_tgf": "rigkit.io.tgf",
}
__all__ = list(_EXPORTS)
__getattr__ = lazy_exports(__name__, globals(), _EXPORTS)
