"""hardpack.analysis: the numbers of `hardpack analyze` on the same packing, and exact lattice values."""
import json

import numpy as np
import pytest

import hardpack
from conftest import run_cli
from hardpack import analysis


@pytest.fixture(scope="module")
def cli_analysis(packing_3d_path, tmp_path_factory):
    output = tmp_path_factory.mktemp("analysis") / "analysis.json"
    run_cli("analyze", packing_3d_path, "-o", output, "--per-particle", "--quiet",
            "--only", "contacts,fabric,radial,order,voronoi,triclinic", "--rdf-range", "1.5")
    return json.loads(output.read_text())


@pytest.fixture(scope="module")
def packing(packing_3d_path):
    return hardpack.Packing.load(str(packing_3d_path))


def fcc(cells):
    """Touching spheres of radius 1/(2 sqrt 2) on an fcc lattice of unit cubes, cells^3 of them."""
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    corners = np.array([[i, j, k] for i in range(cells) for j in range(cells) for k in range(cells)], dtype=float)
    positions = (corners[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25
    return hardpack.Packing(positions, np.full(len(positions), 0.5 / np.sqrt(2)), (cells,) * 3)


def test_contacts_as_analyze(cli_analysis, packing):
    c = analysis.Contacts().compute(packing)
    expected = cli_analysis["contacts"]
    assert c.tolerance == cli_analysis["tolerances"]["contact_gap"]
    for key in ("C_r", "C", "C_star", "rattler_fraction", "nu", "nu_star", "nu_r", "rattlers", "particles",
                "contact_ends_M", "backbone_contact_ends_M4"):
        assert getattr(c, key) == expected[key], key
    assert (c.c_s_C, c.c_s_C_star) == (expected["compacity"]["c_s_C"], expected["compacity"]["c_s_C_star"])
    assert np.array_equal(c.P_z, expected["P_z"]["all"])
    assert c.isostatic == {k: v for k, v in expected["isostatic"].items() if k != "rattler_rule"}
    assert np.array_equal(c.coordination, expected["per_particle"]["contacts"])
    assert np.array_equal(c.rattler, np.array(expected["per_particle"]["rattler"], dtype=bool))
    assert c.coordination.dtype == np.int32 and c.rattler.dtype == np.bool_
    # Independent: every contact end counted once per particle.
    assert np.array_equal(c.coordination, np.bincount(c.contacts.ravel(), minlength=len(packing)))
    assert c.C_r == pytest.approx(2 * len(c.contacts) / len(packing), rel=1e-15)


def test_fabric_as_analyze(cli_analysis, packing):
    f = analysis.Fabric().compute(packing)
    expected = cli_analysis["fabric"]
    assert f.number_fabric.shape == (3, 3)
    assert np.array_equal(f.number_fabric.ravel(), expected["number_fabric"])
    assert np.array_equal(f.volume_fabric.ravel(), expected["volume_fabric"])
    assert f.g3_definition == expected["g3_definition"]
    # tr F = the contact ends over the particles counted (the rattlers left out).
    assert np.trace(f.number_fabric) == pytest.approx(f.contact_ends / np.count_nonzero(~f.rattler), rel=1e-12)
    assert f.contact_ends / len(packing) == expected["C"]


def test_radial_as_analyze(cli_analysis, packing):
    r = analysis.RadialDistribution(r_max=1.5, bins=500).compute(packing)
    expected = cli_analysis["radial"]
    assert np.array_equal(r.r, expected["r"]) and np.array_equal(r.g, expected["g"])
    assert np.array_equal(r.Z, expected["Z"])
    assert r.fit["Z_m"] == expected["fit"]["Z_m"]
    # Independent: Z at the last edge is 2 (pairs closer than 2 contact distances) / N.
    sigma = packing.radii[:, None] + packing.radii[None, :]
    box = np.array(packing.box)
    d = packing.positions[:, None, :] - packing.positions[None, :, :]
    d -= box * np.round(d / box)
    x = np.sqrt((d ** 2).sum(-1)) / sigma
    assert r.Z[-1] == pytest.approx(2 * np.count_nonzero(np.triu(x < r.edges[-1], 1)) / len(packing), rel=1e-12)


def test_bond_order_as_analyze(cli_analysis, packing):
    b = analysis.BondOrder(neighbours="nearest").compute(packing)
    expected = cli_analysis["order"]["nearest"]
    assert np.array_equal(b.global_q, expected["global_q"])
    assert b.q.shape == (2, len(packing))
    assert np.array_equal(b.q[1], expected_per_particle(cli_analysis, "nearest_q6"))
    v = analysis.BondOrder(neighbours="voronoi").compute(packing)
    assert np.array_equal(v.global_q, cli_analysis["order"]["voronoi"]["global_q"])


def expected_per_particle(cli_analysis, column):
    for section in cli_analysis.values():
        if isinstance(section, dict) and column in section.get("per_particle", {}):
            return np.array(section["per_particle"][column], dtype=float)
    raise KeyError(column)


def test_voronoi_as_analyze(cli_analysis, packing):
    v = analysis.Voronoi().compute(packing)
    n = len(packing)
    for name in ("volume", "local_packing_fraction", "omega"):
        assert getattr(v, name).shape == (n,) and getattr(v, name).dtype == np.float64
    assert np.array_equal(v.volume, expected_per_particle(cli_analysis, "cell_volume"))
    assert np.array_equal(v.omega, expected_per_particle(cli_analysis, "omega"))
    # Independent: the cells tile the box; omega = W / V_g - 1 with V_g = 4/3 pi r^3.
    assert v.volume.sum() == pytest.approx(np.prod(packing.box), rel=1e-12)
    assert np.allclose(v.omega, v.volume / (4 / 3 * np.pi * packing.radii ** 3) - 1, rtol=1e-13)
    assert v.face_offsets[-1] == len(v.face_neighbours) == len(v.face_areas)
    fit = v.k_gamma()
    assert fit.k == cli_analysis["voronoi"]["k_gamma_fit"]["k"]
    assert fit.density(np.array([fit.minimum_volume * 0.5]))[0] == 0


def test_triclinic_as_analyze(cli_analysis, packing):
    t = analysis.Triclinic().compute(packing)
    expected = cli_analysis["triclinic"]
    assert t.cells == expected["cells"] and np.array_equal(t.x, expected["x"])


def test_fcc_lattice_values():
    lattice = fcc(3)
    c = analysis.Contacts(tolerance=1e-9).compute(lattice)
    assert np.all(c.coordination == 12) and c.rattlers == 0
    b = analysis.BondOrder(neighbours="nearest").compute(lattice)
    # Steinhardt et al. (1983): fcc q4 = 0.19094, q6 = 0.57452 over its 12 nearest neighbours.
    assert np.allclose(b.q[0], 0.190941, atol=1e-6) and np.allclose(b.q[1], 0.574524, atol=1e-6)
    v = analysis.Voronoi().compute(lattice)
    assert np.allclose(v.volume, 27 / len(lattice), rtol=1e-12)  # rhombic dodecahedra of a quarter cube
    assert np.isinf(v.k_gamma(minimum="sample").k)
    t = analysis.Triclinic(tolerance=1e-9).compute(lattice)
    assert np.allclose(t.x, [0.5, 0.5, 0, 0])  # contact corners: voronoi/triclinic_cells.hpp's worked case
    assert hardpack.certify(lattice, tolerance=1e-9)["verdict"] == "jammed"


def test_results_before_compute_and_unknown_names():
    with pytest.raises(AttributeError, match="call compute"):
        analysis.Contacts().C
    with pytest.raises(AttributeError, match="no result 'nonsense'"):
        analysis.Contacts().compute(fcc(2)).nonsense
    with pytest.raises(hardpack.ValidationError, match="rattlers: must be one of once, iterative"):
        analysis.Contacts(rattlers="twice")


def test_recompute_leaves_earlier_arrays_intact(packing):
    v = analysis.Voronoi()
    volumes = v.compute(packing).volume
    expected = volumes.copy()
    v.compute(fcc(2))
    assert np.array_equal(volumes, expected)
    assert not volumes.flags.writeable


def test_hexatic_in_2d(packing_2d_path):
    packing = hardpack.Packing.load(str(packing_2d_path))
    h = analysis.Hexatic().compute(packing)
    assert h.local.shape == (len(packing),) and np.all((h.local >= 0) & (h.local <= 1 + 1e-12))
    with pytest.raises(hardpack.ValidationError, match="use Hexatic in 2D"):
        analysis.BondOrder().compute(packing)


def test_certify_as_the_cli(packing_3d_path, tmp_path):
    packing = hardpack.Packing.load(str(packing_3d_path))
    certificate = hardpack.certify(packing)
    output = tmp_path / "certificate.json"
    run_cli("certify", packing_3d_path, "-o", output)
    expected = json.loads(output.read_text())
    assert certificate["verdict"] == expected["verdict"] == "jammed"


def test_periodic_only_analyses_refuse_walls_as_analyze_skips_them():
    """Fabric and g(r) divide by the box volume: for a walled packing they raise, as `hardpack analyze`
    skips their sections (Triclinic too: analyze takes the inner region's cells); contacts use the
    container's volume."""
    positions = np.array([[3, 3, 0.5], [3, 3, 1.5], [3, 3, 2.5]])
    walled = hardpack.Packing(positions, [0.5] * 3, (6.0, 6.0, 10.0), periodic=(False, False, False),
                              container={"type": "cylinder", "axis": "z", "radius": 3})
    for computation in (analysis.Fabric(), analysis.RadialDistribution(), analysis.ModifiedRadialDistribution(),
                        analysis.Triclinic()):
        with pytest.raises(hardpack.ValidationError, match=type(computation).__name__ + ": assumes a periodic box"):
            computation.compute(walled)
    contacts = analysis.Contacts(tolerance=1e-9).compute(walled)
    # nu over the container: 3 (4/3 pi / 8) / (90 pi) = 1/180; each sphere has at most 2 contacts,
    # so all are rattlers and nu_r is all of nu (over the same volume), nu* = 0.
    assert contacts.nu == pytest.approx(1 / 180, rel=1e-15)
    assert contacts.nu_r == pytest.approx(1 / 180, rel=1e-15)
    assert contacts.nu_star == pytest.approx(0, abs=1e-17)


def test_voronoi_cells_are_bounded_by_the_walls():
    """Three unit spheres stacked at z = 0.5, 1.5, 2.5 in a 6 x 6 x 10 box walled on every axis: the
    radical planes are z = 1 and z = 2 and the walls close the cells, so the volumes are 36, 36 and
    36 x 8, and they tile the box."""
    positions = np.array([[3, 3, 0.5], [3, 3, 1.5], [3, 3, 2.5]])
    walled = hardpack.Packing(positions, [0.5] * 3, (6.0, 6.0, 10.0), periodic=(False, False, False))
    cells = analysis.Voronoi().compute(walled)
    np.testing.assert_allclose(cells.volume, [36, 36, 288], rtol=1e-13)
    assert cells.total_volume == pytest.approx(360, rel=1e-13)
