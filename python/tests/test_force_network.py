"""hardpack.analysis.ForceNetwork: the numbers of `hardpack analyze --only forces` on the same file, and
the physics the forces obey (balance on every particle, the stress of the branch vectors, the FCC
crystal's pressure under equal forces)."""
import csv
import json

import numpy as np
import pytest

import hardpack
from conftest import read_with_json_module, run_cli
from hardpack import analysis


@pytest.fixture(scope="module")
def cli_forces(packing_3d_path, tmp_path_factory):
    directory = tmp_path_factory.mktemp("forces")
    run_cli("analyze", packing_3d_path, "-o", directory / "analysis.json", "--per-particle", "--quiet", "--only", "forces",
            "--csv", directory / "csv")
    with open(directory / "csv" / "forces.csv", newline="") as table:
        rows = list(csv.DictReader(table))
    contacts = {name: np.array([float(row[name]) for row in rows]) for name in rows[0]}
    return json.loads((directory / "analysis.json").read_text())["forces"], contacts


@pytest.fixture(scope="module")
def network(packing_3d_path):
    return analysis.ForceNetwork().compute(hardpack.Packing.load(str(packing_3d_path)))


def test_force_network_as_analyze(cli_forces, network):
    expected, table = cli_forces
    f = network
    assert f.source == expected["source"] == "certificate"
    for key in ("force_bearing_contacts", "loaded_particles", "Z_m", "Z_m_loaded", "largest_net_force"):
        assert getattr(f, key) == expected[key], key
    for key in ("f_th", "beta_0_over_N", "components_over_N"):
        assert np.array_equal(getattr(f, key), expected["beta_0"][key]), key
    stress = expected["stress"]
    assert f.stress_unit == stress["unit"]
    assert np.array_equal(f.stress, stress["tensor"]) and np.array_equal(f.deviator, stress["deviator"])
    for key in ("pressure", "deviator_norm", "deviator_norm_over_pressure"):
        assert getattr(f, key) == stress[key], key
    assert np.array_equal(f.z_m, expected["per_particle"]["z_m"])
    # forces.csv, printed with 17 significant digits: the same doubles.
    assert np.array_equal(f.contacts[:, 0], table["i"]) and np.array_equal(f.contacts[:, 1], table["j"])
    for a, axis in enumerate("xyz"):
        assert np.array_equal(f.branch[:, a], table[f"branch_{axis}"])
    assert np.array_equal(f.f_over_mean, table["f_over_mean"])
    m, n = len(f.forces), len(f.z_m)
    assert f.contacts.shape == (m, 2) and f.contacts.dtype == np.uint32
    assert f.branch.shape == (m, 3) and f.forces.dtype == np.float64 and f.z_m.shape == (n,)
    assert f.stress.shape == (3, 3) and f.beta_0.dtype == np.int64


def test_certificate_forces_balance_and_give_the_measured_pressure(packing_3d_path, network):
    positions, radii, box, document = read_with_json_module(packing_3d_path)
    f, box = network, np.array(box)
    i, j = f.contacts[:, 0].astype(int), f.contacts[:, 1].astype(int)
    # Each branch vector is the minimum image of x_j - x_i, at contact distance.
    image = positions[j] - positions[i]
    image -= box * np.round(image / box)
    assert np.allclose(f.branch, image, rtol=0, atol=1e-12)
    length = np.linalg.norm(image, axis=1)
    assert np.all(np.abs(length / (radii[i] + radii[j]) - 1) <= f.tolerance)
    # Balance: the repulsive forces on every particle sum to zero (in mean forces).
    normal = image / length[:, None]
    net = np.zeros_like(positions)
    np.add.at(net, i, -f.forces[:, None] * normal)
    np.add.at(net, j, f.forces[:, None] * normal)
    assert np.abs(net).max() / f.mean_force < 1e-6
    # z_m counts the contacts with F >= 1e-9 <F> (force_network.hpp).
    bearing = f.forces >= 1e-9 * f.forces.mean()
    assert np.array_equal(f.z_m, np.bincount(np.concatenate([i[bearing], j[bearing]]), minlength=len(radii)))
    # sigma = (1/V) sum l (x) F n, scaled so that tr(sigma)/3 = p - 1 of the file's metrics.
    sigma = np.einsum("ca,cb->ab", image, f.forces[:, None] * normal) / np.prod(box)
    p = document["metrics"]["reduced_pressure"]
    assert np.trace(f.stress) / 3 == pytest.approx(p - 1, rel=1e-12)
    assert np.allclose(f.stress, sigma * (p - 1) / (np.trace(sigma) / 3), rtol=1e-12, atol=0)
    assert np.array_equal(f.stress, f.stress.T)
    # beta_0 + the particles with no contact at f/<f> >= f_th = all components; the backbone is one cluster.
    for k in (0, 10, 20):
        above = f.f_over_mean >= f.f_th[k]
        touched = np.unique(np.concatenate([i[above], j[above]]))
        assert f.components[k] - f.beta_0[k] == len(radii) - len(touched)
    assert f.beta_0[0] == 1
    assert np.all(f.beta_0[f.f_th > f.f_over_mean.max()] == 0)


def fcc_with_equal_forces(path, force):
    """Touching spheres on an fcc lattice of unit cubes (3^3 cells), each contact carrying `force`."""
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    corners = np.array([[a, b, c] for a in range(3) for b in range(3) for c in range(3)], dtype=float)
    positions = (corners[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25
    diameter = 1 / np.sqrt(2)
    hardpack.Packing(positions, np.full(len(positions), diameter / 2), (3, 3, 3)).save(str(path))
    d = positions[:, None, :] - positions[None, :, :]
    d -= 3 * np.round(d / 3)
    pairs = np.argwhere(np.triu(np.abs(np.linalg.norm(d, axis=-1) - diameter) < 1e-9, 1))
    document = json.loads(path.read_text())
    document["contact_forces"] = [[int(a), int(b), force] for a, b in pairs]
    path.write_text(json.dumps(document))
    return diameter


def test_fcc_equal_forces_give_the_harmonic_crystal_pressure(tmp_path):
    path = tmp_path / "fcc.json"
    force = 0.7
    diameter = fcc_with_equal_forces(path, force)
    f = analysis.ForceNetwork().compute(hardpack.Packing.load(str(path)))
    assert f.source == "contact_forces"
    assert np.all(f.z_m == 12) and f.Z_m == 12 and f.mean_force == pytest.approx(force, rel=1e-15)
    # -dE/dV of the harmonic crystal: p = 2 sqrt(2) F / d^2, isotropic.
    assert np.allclose(f.stress, 2 * np.sqrt(2) * force / diameter ** 2 * np.eye(3), rtol=1e-12, atol=1e-12)
    assert f.largest_net_force < 1e-12
    # All forces equal the mean: one cluster up to f_th = 1, none above.
    assert np.all(f.beta_0[f.f_th <= 1] == 1) and np.all(f.beta_0[f.f_th > 1] == 0)


def test_overlaps_count_without_forces_and_a_gas_has_none():
    positions = np.array([[1.0, 1.0, 1.0], [1.9, 1.0, 1.0], [3.0, 3.0, 3.0]])
    overlapping = hardpack.Packing(positions, np.full(3, 0.5), (4, 4, 4))
    f = analysis.ForceNetwork().compute(overlapping)
    assert f.source == "overlaps" and np.array_equal(f.z_m, [1, 1, 0]) and f.force_bearing_contacts == 1
    assert np.array_equal(f.contacts, [[0, 1]])
    with pytest.raises(AttributeError, match="no result 'stress'"):
        f.stress
    gas = hardpack.Packing(positions, np.full(3, 0.1), (4, 4, 4))
    with pytest.raises(hardpack.ValidationError, match="ForceNetwork: no contact_forces in the file, and the certificate"):
        analysis.ForceNetwork().compute(gas)
    with pytest.raises(hardpack.ValidationError, match="threshold_step"):
        analysis.ForceNetwork(threshold_step=0)
