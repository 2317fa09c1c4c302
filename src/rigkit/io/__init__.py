"""File formats: meshes (OBJ/OFF/PLY/STL/MEDIT), TGF rigs, DMAT matrices, glTF."""

from rigkit.io.atomic import atomic_write
from rigkit.io.dmat import read_dmat, write_dmat
from rigkit.io.meshes import read_mesh, read_medit, write_medit, write_mesh
from rigkit.io.tgf import read_tgf, write_tgf

__all__ = [
    "atomic_write",
    "read_dmat",
    "write_dmat",
    "read_mesh",
    "write_mesh",
    "read_medit",
    "write_medit",
    "read_tgf",
    "write_tgf",
]
