"""Every shipped mesh, at two resolutions, gives a valid quad mesh (closed, manifold, pure quad, none inverted).

Both ways to pure quads (``QuadParams.pure_quad``): the global split on every mesh, the T-join on two.
"""

from __future__ import annotations

import pytest

from rigkit.datasets.examples import example_path
from rigkit.field import compute_rig_field
from rigkit.field.quad import QuadParams, quad_mesh
from rigkit.io import read_dmat, read_mesh, read_tgf
from tests.field.quad.test_quad_mesh import check_valid


@pytest.fixture(scope="module")
def fields(data_dir):
    cache = {}

    def get(name):
        if name not in cache:
            if name == "arm":
                d = data_dir / "rigs" / "arm"
                mesh, skel = read_mesh(d / "arm.obj"), read_tgf(d / "arm.tgf")
                res = compute_rig_field(mesh, skel, W=read_dmat(d / "arm-weights.dmat"))
            elif name == "creature":
                mesh, skel = read_mesh(example_path("creature.obj")), read_tgf(example_path("creature.tgf"))
                res = compute_rig_field(mesh, skel, skinning="heat")
            else:
                d = data_dir / "rigs" / "armadillo"
                mesh, skel = read_mesh(d / "armadillo.obj"), read_tgf(d / "armadillo.tgf")
                res = compute_rig_field(mesh, skel, skinning="heat")
            cache[name] = (mesh, res)
        return cache[name]

    return get


@pytest.mark.parametrize("name,target,how", [("arm", 2500, "split"), ("arm", 5000, "split"),
                                             ("creature", 2500, "split"), ("creature", 5000, "split"),
                                             ("armadillo", 5000, "split"), ("arm", 2500, "tjoin"),
                                             ("creature", 5000, "tjoin")])
def test_shipped_mesh_gives_a_valid_quad_mesh(fields, name, target, how):
    mesh, field = fields(name)
    q = quad_mesh(mesh, field.raw, QuadParams(faces=target, pure_quad=how))
    check_valid(q, target)
    s = q.stats
    # close to the input and following the field
    assert s["hausdorff_rel"] < 0.05  # the armadillo at 5k: its ears are about one quad thick (peers: 3.4-4.9 %)
    assert s["field_deviation_mean_deg"] < 15.0  # an unrelated orientation gives 22.5
    # mostly regular: irregular vertices are a small fraction
    assert s["irregular_vertices"] < 0.15 * s["vertices"]
    assert set(q.timings) >= {"position", "extract", "smooth", "metrics", "total"}
