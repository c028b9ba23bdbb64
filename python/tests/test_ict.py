"""The ICT face kit (../shared/data/ict-facekit: 26,719 vertices, 17 parts):
read through morph.read_mesh, morphed and rigged as the C++ engine does.
Skips when the shared data is absent."""
import subprocess

import numpy as np
import pytest

import meshes
import morph
from test_frames import morph_exe, run_ts

FOLDER = meshes.shared_data("ict-facekit")
if FOLDER is None:
    pytest.skip("../shared/data/ict-facekit not found (MORPH_SHARED_DATA): no ICT face tests",
                allow_module_level=True)


def shape(name):
    return morph.read_mesh(f"{FOLDER}/{name}.obj")


@pytest.fixture(scope="module")
def face():
    neutral, tris = shape("generic_neutral_mesh")
    return neutral, tris, {name: shape(name)[0] for name in ["jawOpen", "mouthSmile_L", "eyeBlink_R"]}


def test_read_mesh_gives_the_kits_counts(face):
    neutral, tris, targets = face
    assert neutral.shape == (26719, 3) and neutral.dtype == np.float32
    assert tris.shape == (52220, 3) and tris.dtype == np.uint32
    assert all(t.shape == neutral.shape for t in targets.values())


def test_jaw_open_equals_morph_run(tmp_path, face):
    neutral, tris, targets = face
    out = tmp_path / "out"
    subprocess.run([morph_exe(), "run", f"{FOLDER}/generic_neutral_mesh.obj", f"{FOLDER}/jawOpen.obj", "-o",
                    str(out), "-n", "3", "-q"], check=True)
    m = morph.Morph(neutral, targets["jawOpen"], tris)
    for k, t in enumerate(run_ts(3)):
        expected = morph.read_mesh(out / f"frame_{k:04d}.obj")[0]
        assert np.array_equal(meshes.bits(m.frame(t)), meshes.bits(expected)), k
    assert m.report["boundary_components"] > 0 and not m.report["closed"]


def test_rig_single_weights_equal_each_targets_morph(face):
    neutral, tris, targets = face
    rig = morph.Rig(neutral, targets, tris, method="uniform")
    assert rig.targets == list(targets)
    for name, target in targets.items():
        still = np.all(meshes.bits(target) == meshes.bits(neutral), axis=1)
        expected = np.where(still[:, None], neutral, morph.Morph(neutral, target, tris, method="uniform").frame(0.6))
        assert np.array_equal(meshes.bits(rig.frame({name: 0.6})), meshes.bits(expected)), name
    both = rig.frame({"jawOpen": 1.0, "eyeBlink_R": 1.0})
    assert np.isfinite(both).all()
