"""morph.Rig: one active weight gives that target's plan, bit for bit, on the
vertices the target moves; the others stay at the neutral position exactly
(as tests/engine/rig_test.cpp SingleTargetIsItsPlansEvaluation has it: for linear,
(1 - w)·P + w·P need not round to P)."""
import re

import numpy as np
import pytest

import meshes
import morph


def rig_case(method="uniform"):
    v, t = meshes.capsule(12, 10)
    bend = meshes.bent(v)
    wide = v * np.float32([1.5, 1.0, 1.0])  # moves only the vertices off the axis
    targets = {"bend": bend, "wide": wide}
    return v, targets, t, morph.Rig(v, targets, t, method=method)


@pytest.mark.parametrize("method", ["paper", "uniform", "linear", "axis"])
def test_single_weight_is_the_targets_plan(method):
    v, targets, t, rig = rig_case(method)
    assert rig.targets == ["bend", "wide"] and rig.method == method
    for k, (name, target) in enumerate(targets.items()):
        m = morph.Morph(v, target, t, method=method)
        still = np.all(meshes.bits(target) == meshes.bits(v), axis=1)
        assert still.any() and not still.all()
        for w in [0.25, 0.5, np.float32(0.8), 1.0]:
            weights = [0.0, 0.0]
            weights[k] = w
            expected = np.where(still[:, None], v, m.frame(w))
            assert np.array_equal(meshes.bits(rig.frame(weights)), meshes.bits(expected)), (name, w)
            assert np.array_equal(meshes.bits(rig.frame({name: w})), meshes.bits(expected)), (name, w)


@pytest.mark.parametrize("segments", [1, 2, 3])
def test_keyed_single_weight_is_the_targets_morph_everywhere(segments):
    # Keyed stores the vertices ARAP moves on the way too: the frame is the
    # target's own keyed Morph's on every vertex, bit for bit.
    v, targets, t, _ = rig_case("uniform")
    rig = morph.Rig(v, targets, t, segments=segments)
    assert rig.method == "keyed" and rig.segments == segments
    moved = sum(int(np.any(target != v, axis=1).sum()) for target in targets.values())
    assert rig.entry_count > moved  # the bend's ARAP path moves more than the bend does
    for k, (name, target) in enumerate(targets.items()):
        m = morph.Morph(v, target, t, method="keyed", segments=segments)
        for w in [0.2, 0.5, np.float32(0.7), 1.0]:
            assert np.array_equal(meshes.bits(rig.frame({name: w})), meshes.bits(m.frame(w))), (name, w)
    assert np.array_equal(meshes.bits(rig.frame({"bend": 1.0})), meshes.bits(targets["bend"]))


def test_zero_weights_give_the_neutral_mesh_and_one_the_target():
    v, targets, t, rig = rig_case()
    assert np.array_equal(meshes.bits(rig.frame([0, 0])), meshes.bits(v))
    assert np.array_equal(meshes.bits(rig.frame({})), meshes.bits(v))
    assert np.array_equal(meshes.bits(rig.frame([float("nan"), -1.0])), meshes.bits(v))
    assert np.array_equal(meshes.bits(rig.frame({"bend": 1.0})), meshes.bits(targets["bend"]))


def test_planes_entries_and_out():
    v, targets, t, rig = rig_case()
    assert set(rig.planes) == {"bend", "wide"}
    assert rig.planes["bend"] == morph.Morph(v, targets["bend"], t, method="uniform").report["chosen_plane"]
    assert rig.vertex_count == len(v)
    moved = sum(int(np.any(target != v, axis=1).sum()) for target in targets.values())
    assert rig.entry_count == moved
    buf = np.empty_like(v)
    assert rig.frame([0.3, 0.6], out=buf) is buf
    assert np.array_equal(meshes.bits(buf), meshes.bits(rig.frame({"wide": 0.6, "bend": 0.3})))
    assert repr(rig) == f"<morph.Rig uniform, {len(v)} vertices, 2 targets>"


def test_no_targets_is_the_neutral_mesh():
    v, t = meshes.capsule(4, 5)
    rig = morph.Rig(v, {}, t)
    assert np.array_equal(meshes.bits(rig.frame([])), meshes.bits(v))


def raises(exc, message, fn, *args, **kwargs):
    with pytest.raises(exc, match="^" + re.escape(message) + "$"):
        fn(*args, **kwargs)


V, TARGETS, T, RIG = rig_case()
N = len(V)
FIRST_USE_OF_LAST = int(np.nonzero((T == N - 1).any(axis=1))[0][0])  # the first triangle of the top fan

# (id, a call, the message).
BAD_RIG_CASES = [
    ("method_arap", lambda: morph.Rig(V, TARGETS, T, method="arap"),
     "a rig's method must be keyed, paper, uniform, linear or axis (got 'arap')"),
    ("method_midpoint", lambda: morph.Rig(V, TARGETS, T, method="midpoint"),
     "a rig's method must be keyed, paper, uniform, linear or axis (got 'midpoint')"),
    ("segments_zero", lambda: morph.Rig(V, TARGETS, T, segments=0), "segments must be between 1 and 16 (got 0)"),
    ("method_unknown", lambda: morph.Rig(V, TARGETS, T, method="cubic"),
     "'cubic' is not linear, paper, uniform, axis, midpoint, keyed or arap"),
    ("target_short", lambda: morph.Rig(V, {"bend": TARGETS["bend"][:-1]}, T),
     f"bend: triangle {FIRST_USE_OF_LAST} has vertex index {N - 1} out of range ({N - 1} vertices)"),
    ("target_nan", lambda: morph.Rig(V, {"bend": np.full_like(V, np.nan)}, T),
     "bend: vertex 0 has a non-finite coordinate"),
    ("target_shape", lambda: morph.Rig(V, {"bend": V[:, :2]}, T),
     f"targets['bend']: expected an array of shape (N, 3) of float32, got shape ({N}, 2)"),
    ("target_name_empty", lambda: morph.Rig(V, {"": V}, T), "a target has an empty name"),
    ("target_name_not_str", lambda: morph.Rig(V, {1: V}, T), "targets: every name must be a str"),
    ("neutral_nan", lambda: morph.Rig(np.full_like(V, np.nan), TARGETS, T),
     "neutral mesh: vertex 0 has a non-finite coordinate"),
    ("weights_count", lambda: RIG.frame([0.5]), "weights: expected 2 (one per target), got 1"),
    ("weights_unknown_name", lambda: RIG.frame({"smile": 0.5}), "weights: no target 'smile' in the rig"),
    ("weights_not_numbers", lambda: RIG.frame({"bend": "half"}), "weights: 'bend' is not a number"),
]


@pytest.mark.parametrize("call,message", [c[1:] for c in BAD_RIG_CASES], ids=[c[0] for c in BAD_RIG_CASES])
def test_bad_rig_input_is_value_error(call, message):
    raises(ValueError, message, call)
