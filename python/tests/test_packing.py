"""hardpack.Packing: arrays as documented (shapes, dtypes, read-only), checked against the file read by
Python's own json module; every convert format round trip; bad files named with their line."""
import gc
import json

import numpy as np
import pytest

import hardpack
from conftest import read_with_json_module, run_cli


def minimum_image_gaps(positions, radii, box):
    """Relative gaps of every pair i < j, by brute force: |x_i - x_j| / (r_i + r_j) - 1."""
    box = np.asarray(box)
    separation = positions[:, None, :] - positions[None, :, :]
    separation -= box * np.round(separation / box)
    distance = np.sqrt((separation ** 2).sum(axis=-1))
    return distance / (radii[:, None] + radii[None, :]) - 1


def test_arrays_match_the_file(packing_3d_path):
    positions, radii, box, document = read_with_json_module(packing_3d_path)
    packing = hardpack.Packing.load(str(packing_3d_path))
    n = len(radii)
    assert packing.dimension == 3 and len(packing) == n
    assert packing.positions.shape == (n, 3) and packing.positions.dtype == np.float64
    assert packing.radii.shape == (n,) and packing.radii.dtype == np.float64
    assert np.array_equal(packing.positions, positions) and np.array_equal(packing.radii, radii)
    assert packing.box == box
    assert packing.metrics == document["metrics"]
    assert packing.document["scene"] == document["scene"]
    assert packing.contact_tolerance == document["metrics"]["contact_tolerance"]


def test_contacts_are_every_pair_below_the_tolerance(packing_3d_path):
    packing = hardpack.Packing.load(str(packing_3d_path))
    contacts, gaps = packing.contacts, packing.gaps
    assert contacts.ndim == 2 and contacts.shape[1] == 2 and contacts.dtype == np.uint32
    assert gaps.shape == (len(contacts),) and gaps.dtype == np.float64
    brute = minimum_image_gaps(packing.positions, packing.radii, packing.box)
    i, j = np.nonzero(np.triu(brute < packing.contact_tolerance, k=1))
    assert np.array_equal(contacts, np.column_stack([i, j]))  # sorted by (i, j), i < j
    assert np.allclose(gaps, brute[i, j], rtol=0, atol=1e-12)
    # The file's own contact list ([i, j, gap]) is the same network.
    file_contacts = np.array(json.loads(packing_3d_path.read_text())["contacts"])
    assert np.array_equal(contacts, file_contacts[:, :2].astype(np.uint32))


def test_returned_arrays_cannot_change_the_packing(packing_3d_path):
    packing = hardpack.Packing.load(str(packing_3d_path))
    before = packing.positions.copy()
    for array in (packing.positions, packing.radii, packing.contacts, packing.gaps):
        assert not array.flags.writeable
        with pytest.raises(ValueError):
            array[0] = 0
        with pytest.raises(ValueError):
            array.flags.writeable = True
    copy = np.array(packing.positions)
    copy[:] = 0
    metrics = packing.metrics
    recorded = metrics["packing_fraction"]
    metrics["packing_fraction"] = -1
    assert np.array_equal(packing.positions, before)
    assert packing.metrics["packing_fraction"] == recorded
    # A view keeps its packing alive.
    radii = packing.radii
    expected = radii.copy()
    del packing
    gc.collect()
    assert np.array_equal(radii, expected)


def test_packing_from_arrays_is_validated():
    box = (2.0, 2.0)
    packing = hardpack.Packing(np.array([[0.5, 0.5], [1.5, 1.5]]), [0.5, 0.5], box)
    assert len(packing) == 2 and packing.packing_fraction == pytest.approx(np.pi / 8)
    with pytest.raises(hardpack.ValidationError, match=r"particles\.positions\[1\]\[0\]: must lie in \[0, L\)"):
        hardpack.Packing(np.array([[0.5, 0.5], [2.5, 1.5]]), [0.5, 0.5], box)
    with pytest.raises(hardpack.ValidationError, match=r"particles\.radii\[1\]: must be > 0"):
        hardpack.Packing(np.array([[0.5, 0.5], [1.5, 1.5]]), [0.5, -0.5], box)
    with pytest.raises(hardpack.ValidationError, match=r"positions: must have shape \(2, 2\)"):
        hardpack.Packing(np.zeros((2, 3)), [0.5, 0.5], box)


FORMATS = ["json", "lammps-data", "lammps-dump", "extxyz", "csv", "text", "xyzd"]
EXTENSIONS = {"json": ".json", "lammps-data": ".data", "lammps-dump": ".dump", "extxyz": ".xyz", "csv": ".csv",
              "text": ".txt", "xyzd": ".xyzd"}


@pytest.mark.parametrize("name", FORMATS)
def test_every_format_round_trips_as_the_cli_converts(tmp_path, packing_3d_path, name):
    packing = hardpack.Packing.load(str(packing_3d_path))
    path = tmp_path / ("python" + EXTENSIONS[name])
    box = packing.box if name in ("csv", "text", "xyzd") else None
    packing.save(str(path))
    again = hardpack.Packing.load(str(path), box=box, xyzd_diameters="stored" if name == "xyzd" else "automatic")
    # The CLI's convert writes the same file from the same packing.
    cli_path = tmp_path / ("cli" + EXTENSIONS[name])
    run_cli("convert", packing_3d_path, cli_path)
    if name != "json":  # json files differ in their provenance only
        assert path.read_bytes() == cli_path.read_bytes()
    assert np.allclose(again.positions, packing.positions, rtol=0, atol=1e-12 * max(packing.box))
    assert np.allclose(again.radii, packing.radii, rtol=1e-12, atol=0)
    if name == "json":
        assert np.array_equal(again.positions, packing.positions) and again.metrics == packing.metrics


def test_options_that_do_not_apply_are_errors(tmp_path, packing_3d_path):
    with pytest.raises(hardpack.ValidationError, match="does not apply to json input"):
        hardpack.Packing.load(str(packing_3d_path), wrap=True)
    packing = hardpack.Packing.load(str(packing_3d_path))
    with pytest.raises(hardpack.ValidationError, match="only to lammps-data"):
        packing.save(str(tmp_path / "p.xyz"), lammps_density=2.0)
    with pytest.raises(hardpack.ValidationError, match="unknown format 'pdb'"):
        packing.save(str(tmp_path / "p.pdb"), format="pdb")


def test_bad_packing_file_names_file_and_line(tmp_path):
    path = tmp_path / "bad.xyz"
    path.write_text('2\nLattice="3 0 0 0 3 0 0 0 3" Properties=species:S:1:pos:R:3:radius:R:1 pbc="T T T"\n'
                    "X 0.5 0.5 0.5 0.5\nX 1.5 oops 1.5 0.5\n")
    with pytest.raises(hardpack.ValidationError) as raised:
        hardpack.Packing.load(str(path))
    assert str(path) in str(raised.value) and "4" in str(raised.value)
    # The same message as `hardpack convert`.
    result = run_cli("convert", path, tmp_path / "out.json", check=False)
    assert result.returncode == 2 and str(raised.value) in result.stderr
    path = tmp_path / "bad.json"
    path.write_text('{"format": "hardpack-packing", "version": 1,\n "dimension": 3,,}')
    with pytest.raises(hardpack.ValidationError, match=str(path)):
        hardpack.Packing.load(str(path))


def test_overlaps_are_refused_as_convert_refuses_them(tmp_path):
    path = tmp_path / "overlap.csv"
    path.write_text("x,y,radius\n0.5,0.5,0.5\n1.2,0.5,0.5\n")
    with pytest.raises(hardpack.ValidationError, match="overlapping pair"):
        hardpack.Packing.load(str(path), box=(3.0, 3.0))
    assert len(hardpack.Packing.load(str(path), box=(3.0, 3.0), overlap_tolerance=None)) == 2


def can():
    """Three spheres of radius 0.5 in a closed can along z (radius 3, box 6 x 6 x 10), each touching a wall."""
    positions = np.array([[3, 3, 0.5], [5.5, 3, 9.5], [0.5, 3, 5.125]])
    return hardpack.Packing(positions, [0.5] * 3, (6.0, 6.0, 10.0), periodic=(False, False, False),
                            container={"type": "cylinder", "axis": "z", "radius": 3})


def test_the_boundary_as_the_packing_file_holds_it(tmp_path):
    packing = can()
    assert packing.periodic == (False, False, False)
    assert packing.container == {"type": "cylinder", "axis": "z", "radius": 3.0}
    # The packing fraction is over the container: 3 (4/3 pi 0.5^3) / (pi 3^2 10) = 1 / 180.
    assert packing.container_volume == np.pi * 9 * 10
    assert packing.packing_fraction == pytest.approx(1 / 180, rel=1e-15)
    periodic = hardpack.Packing(np.array([[0.5, 0.5], [1.5, 1.5]]), [0.5, 0.5], (2.0, 2.0))
    assert periodic.periodic == (True, True) and periodic.container is None and periodic.container_volume == 4.0
    # Through the file and back, as python's json module reads it.
    packing.save(str(tmp_path / "can.json"))
    document = json.loads((tmp_path / "can.json").read_text())
    assert document["box"]["periodic"] == [False, False, False]
    assert document["container"] == {"type": "cylinder", "axis": "z", "radius": 3.0}
    again = hardpack.Packing.load(str(tmp_path / "can.json"))
    assert again.periodic == packing.periodic and again.container == packing.container
    # A dump cannot hold the container: load takes it as convert's --container does.
    hardpack.Packing(packing.positions, packing.radii, packing.box, periodic=(False, False, False)).save(
        str(tmp_path / "can.dump"))
    dumped = hardpack.Packing.load(str(tmp_path / "can.dump"), container={"type": "cylinder", "radius": 3})
    assert dumped.container == packing.container and np.array_equal(dumped.positions, packing.positions)


def test_a_bad_boundary_is_refused_naming_the_key():
    positions = np.array([[3, 3, 0.5], [5.5, 3, 9.5]])
    with pytest.raises(hardpack.ValidationError, match="periodic: must hold 3 flags"):
        hardpack.Packing(positions, [0.5] * 2, (6.0, 6.0, 10.0), periodic=(False, False))
    with pytest.raises(hardpack.ValidationError, match="container: the container bounds the box along x, which must then be walled"):
        hardpack.Packing(positions, [0.5] * 2, (6.0, 6.0, 10.0), container={"type": "cylinder", "radius": 3})
    with pytest.raises(hardpack.ValidationError, match=r"particles\.positions\[1\]: .*crosses the wall container"):
        hardpack.Packing(positions, [0.5] * 2, (6.0, 6.0, 10.0), periodic=(False, False, True),
                         container={"type": "cylinder", "radius": 2.5})
    with pytest.raises(hardpack.ValidationError, match=r"container\.type: must be one of"):
        hardpack.Packing(positions, [0.5] * 2, (6.0, 6.0, 10.0), periodic=(False, False, True), container={"type": "cone"})
