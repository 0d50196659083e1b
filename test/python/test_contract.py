"""One contract between C++ and Python: the feature schema version, feature widths, class list,
class columns and the ordered model inputs that include/ogr3mot/tracking_graph.h defines (exported
by the bindings) equal what scripts/ogr3mot_tools writes down once; a graph built by the bindings
has those widths and fields; the shipped models carry the same schema and classes."""
from __future__ import annotations

import json

import pytest
import torch
from conftest import REPO_ROOT, linear_scene
from ogr3mot_tools import nmp
from ogr3mot_tools.graph_shards import FEATURE_FIELDS, INDEX_FIELDS
from ogr3mot_tools.sequence import TRACKING_CLASSES, write_sequence

SHIPPED_MODELS = sorted((REPO_ROOT / "models").glob("*.pt"))


@pytest.fixture(scope="module")
def bindings():
    import ogr3mot_py  # built by scripts/test.sh, on PYTHONPATH from devel/setup.bash

    return ogr3mot_py


def test_python_constants_equal_the_cpp_ones(bindings) -> None:
    assert nmp.FEATURE_SCHEMA_VERSION == bindings.FEATURE_SCHEMA_VERSION
    assert (nmp.DETECTION_DIM, nmp.TRACK_DIM, nmp.DETECTION_EDGE_DIM, nmp.TRACK_EDGE_DIM) == (
        bindings.DETECTION_FEATURE_DIM, bindings.TRACK_FEATURE_DIM, bindings.DETECTION_EDGE_FEATURE_DIM,
        bindings.TRACK_EDGE_FEATURE_DIM)
    assert nmp.CLASSES == list(TRACKING_CLASSES) == list(bindings.CLASSES)
    assert nmp.DETECTION_CLASS_COLUMN == bindings.DETECTION_CLASS_COLUMN
    assert tuple(nmp.MODEL_INPUTS) == tuple(bindings.MODEL_INPUTS) == FEATURE_FIELDS + INDEX_FIELDS


def test_a_graph_of_the_bindings_has_the_contract_fields_and_widths(bindings, tmp_path) -> None:
    path = tmp_path / "scene.json"
    write_sequence(linear_scene("contract", num_frames=6), path)
    graph = bindings.generate_graphs(str(path), str(REPO_ROOT / "config" / "tracker.yaml"))[-1]
    for name in nmp.MODEL_INPUTS[:4]:
        assert graph[name].shape[1] == nmp.FEATURE_WIDTHS[name], name
    for name in nmp.MODEL_INPUTS[4:]:
        assert graph[name].ndim == 1, name
    # The one-hot class sits where both sides say: every detection here is a car.
    classes = graph["detection_features"][:, nmp.DETECTION_CLASS_COLUMNS].argmax(1)
    assert (classes == nmp.CLASSES.index("car")).all() and len(classes) > 0
    tensors = nmp.graph_tensors(graph)
    assert [t.dtype for t in tensors] == [torch.float32] * 4 + [torch.int64] * 4


@pytest.mark.parametrize("path", SHIPPED_MODELS, ids=[p.name for p in SHIPPED_MODELS])
def test_shipped_models_carry_the_contract(bindings, path) -> None:
    model = torch.jit.load(str(path))
    assert model.feature_schema_version == bindings.FEATURE_SCHEMA_VERSION
    assert list(model.classes) == list(bindings.CLASSES)
    info = json.loads(model.training_info)
    assert info["feature_schema_version"] == bindings.FEATURE_SCHEMA_VERSION
