"""Padding a graph to CUDA-graph buckets cannot change a real score: both shipped models give the
unpadded scores on padded graphs (on the CPU; the GPU benchmark, scripts/benchmark_cuda_graphs.py,
replays the same padded inputs)."""
from __future__ import annotations

import pytest
import torch
from conftest import REPO_ROOT
from ogr3mot_tools.nmp import graph_tensors
from ogr3mot_tools.padding import bucket_of, buckets_for, padded, real_rows
from ogr3mot_tools.sequence import write_sequence
from ogr3mot_tools.synthetic import SceneConfig, generate_scene

CONFIG = REPO_ROOT / "config" / "tracker.yaml"


def test_buckets_are_powers_of_two_with_room_for_the_padding_row() -> None:
    assert [bucket_of(n) for n in (0, 15, 16, 31, 32, 600)] == [16, 16, 32, 32, 64, 1024]


@pytest.mark.parametrize("model_name", ["kitti.pt", "synthetic.pt"])
def test_padded_graphs_give_the_unpadded_scores(model_name, tmp_path) -> None:
    import ogr3mot_py

    path = tmp_path / "scene.json"
    write_sequence(generate_scene("pad", 321, SceneConfig(duration_s=6.0, objects=25)), path)
    graphs = ogr3mot_py.generate_graphs(str(path), str(CONFIG))
    assert len(graphs[0]["track_gt"]) == 0 and len(graphs[-1]["track_gt"]) > 0  # with and without tracks
    model = torch.jit.load(str(REPO_ROOT / "models" / model_name)).eval()
    worst = 0.0
    with torch.no_grad():
        for graph in graphs[::3]:
            inputs = graph_tensors(graph)
            grown = padded(inputs, buckets_for(inputs))
            assert grown[0].size(0) > inputs[0].size(0)
            for plain, from_padded in zip(model(*inputs), real_rows(model(*grown), inputs)):
                assert plain.shape == from_padded.shape
                if plain.numel():
                    worst = max(worst, float((plain - from_padded).abs().max()))
    assert worst <= 1e-5, worst


def test_a_graph_larger_than_its_buckets_is_refused() -> None:
    inputs = [torch.zeros(16, 19), torch.zeros(0, 15), torch.zeros(0, 11), torch.zeros(0, 3)] + \
        [torch.zeros(0, dtype=torch.int64)] * 4
    with pytest.raises(ValueError, match="does not fit"):
        padded(inputs, (16, 16, 16, 16))
