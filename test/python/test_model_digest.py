"""The weights digest: export records a SHA-256 of the state dict, the C++ loader recomputes it
and refuses a model whose weights changed after export; a model without a digest still loads."""
from __future__ import annotations

import pytest
import torch
from ogr3mot_tools.nmp import NmpNetwork, weights_digest
from ogr3mot_tools.training import TrainingConfig, export


@pytest.fixture(scope="module")
def bindings():
    import ogr3mot_py  # built by scripts/test.sh, on PYTHONPATH from devel/setup.bash

    return ogr3mot_py


@pytest.fixture
def exported(tmp_path):
    torch.manual_seed(0)
    path = tmp_path / "model.pt"
    export(NmpNetwork(iterations=1), path, TrainingConfig(iterations=1), {"test": True})
    return path


def test_an_exported_model_carries_the_digest_that_the_cpp_loader_recomputes(bindings, exported) -> None:
    model = torch.jit.load(str(exported))
    assert len(model.weights_sha256) == 64
    assert model.weights_sha256 == weights_digest(model)
    bindings.NmpClassifier(str(exported), "cpu", 3, True)  # loads: C++ computed the same digest


def test_weights_changed_after_export_are_refused(bindings, exported, tmp_path) -> None:
    model = torch.jit.load(str(exported))
    with torch.no_grad():
        dict(model.named_parameters())["classify_detection.0.bias"][0] += 1e-3
    edited = tmp_path / "edited.pt"
    model.save(str(edited))
    with pytest.raises(bindings.ModelLoadError, match="do not match the digest recorded at export"):
        bindings.NmpClassifier(str(edited), "cpu", 3, True)


def test_a_model_without_a_digest_loads(bindings, exported, tmp_path) -> None:
    model = torch.jit.load(str(exported))
    model.weights_sha256 = ""
    older = tmp_path / "older.pt"
    model.save(str(older))
    bindings.NmpClassifier(str(older), "cpu", 3, True)
