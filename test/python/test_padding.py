"""Padding a graph to CUDA-graph buckets cannot change a real score: both shipped models give the
unpadded scores on padded graphs (on the CPU; the GPU benchmark, scripts/benchmark_cuda_graphs.py,
replays the same padded inputs). The C++ classifier's CUDA-graph path pads exactly as the Python
tools do."""
from __future__ import annotations

import pytest
import torch
from conftest import REPO_ROOT
from ogr3mot_tools.nmp import DETECTION_DIM, DETECTION_EDGE_DIM, MODEL_INPUTS, TRACK_DIM, TRACK_EDGE_DIM, graph_tensors
from ogr3mot_tools.padding import bucket_of, buckets_for, padded, real_rows
from ogr3mot_tools.sequence import write_sequence
from ogr3mot_tools.synthetic import SceneConfig, generate_scene

CONFIG = REPO_ROOT / "config" / "tracker.yaml"


def test_buckets_are_powers_of_two_with_room_for_the_padding_row() -> None:
    assert [bucket_of(n) for n in (0, 15, 16, 31, 32, 600)] == [16, 16, 32, 32, 64, 1024]
    rows = [torch.zeros(n, 1) for n in (15, 3, 40, 2)]
    assert buckets_for(rows) == (64, 64, 64, 64)  # one size for every kind: the largest kind's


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


@pytest.mark.parametrize("model_name", ["kitti.pt", "synthetic.pt"])
def test_the_cpp_padding_is_the_python_padding_and_keeps_the_cpp_scores(model_name, tmp_path) -> None:
    import ogr3mot_py

    path = tmp_path / "scene.json"
    write_sequence(generate_scene("pad", 654, SceneConfig(duration_s=4.0, objects=20)), path)
    graphs = ogr3mot_py.generate_graphs(str(path), str(CONFIG))[::4]
    info = torch.jit.load(str(REPO_ROOT / "models" / model_name))
    window, velocity = int(info.window_frames), bool(info.use_velocity)
    classifier = ogr3mot_py.NmpClassifier(str(REPO_ROOT / "models" / model_name), "cpu", window, velocity)
    worst = 0.0
    for graph in graphs:
        inputs = graph_tensors(graph)
        from_cpp = ogr3mot_py.pad_graph(graph)
        for name, expected in zip(MODEL_INPUTS, padded(inputs, buckets_for(inputs))):
            assert torch.equal(torch.as_tensor(from_cpp[name]), expected), name
        plain, grown = classifier.classify(graph), classifier.classify(from_cpp)
        for head, rows in zip(("detection", "detection_edge", "track_edge"), (0, 2, 3)):
            real = grown[head][:inputs[rows].size(0)]
            assert real.shape == plain[head].shape
            if real.size:
                worst = max(worst, float(abs(real - plain[head]).max()))
    assert worst <= 1e-5, worst


def cuda_against_cpu(tmp_path, seed: int, **options) -> tuple:
    """A synthetic scene's last graph classified by the shipped model on the CPU and by a
    classifier asked for CUDA with `options` (the CPU without a GPU): (that classifier, the
    largest score difference)."""
    import ogr3mot_py

    path = tmp_path / "scene.json"
    write_sequence(generate_scene(f"cuda{seed}", seed, SceneConfig(duration_s=2.0, objects=10)), path)
    graph = ogr3mot_py.generate_graphs(str(path), str(CONFIG))[-1]
    model = str(REPO_ROOT / "models" / "synthetic.pt")
    plain = ogr3mot_py.NmpClassifier(model, "cpu").classify(graph)
    requested = ogr3mot_py.NmpClassifier(model, "cuda", **options)
    scores = requested.classify(graph)
    heads = ("detection", "detection_edge", "track_edge")
    for head in heads:
        assert scores[head].shape == plain[head].shape
    return requested, max(float(abs(scores[h] - plain[h]).max(initial=0.0)) for h in heads)


def test_cuda_graphs_give_the_eager_scores_and_fall_back_without_a_gpu(tmp_path) -> None:
    requested, worst = cuda_against_cpu(tmp_path, 987, cuda_graphs=True)
    assert worst <= 1e-5
    stats = requested.cuda_graph_stats
    if requested.compute_device == "cpu":  # no GPU (CI): eager on the CPU, nothing captured
        assert stats == {"captured": 0, "replays": 0, "eager_runs": 0, "capture_ms": 0.0}
    else:
        assert (stats["captured"], stats["replays"], stats["eager_runs"]) == (8, 1, 0)  # buckets 16-2,048 at load


def test_tf32_is_fp32_on_the_cpu_and_close_to_it_on_a_gpu(tmp_path) -> None:
    requested, worst = cuda_against_cpu(tmp_path, 988, tf32=True)
    # On the CPU (CI) the option changes nothing; TF32 rounds the products' inputs to 10 bits.
    assert worst <= (0.0 if requested.compute_device == "cpu" else 5e-2)


def test_a_graph_larger_than_its_buckets_is_refused() -> None:
    inputs = [torch.zeros(16, DETECTION_DIM), torch.zeros(0, TRACK_DIM), torch.zeros(0, DETECTION_EDGE_DIM),
              torch.zeros(0, TRACK_EDGE_DIM)] + \
        [torch.zeros(0, dtype=torch.int64)] * 4
    with pytest.raises(ValueError, match="does not fit"):
        padded(inputs, (16, 16, 16, 16))
