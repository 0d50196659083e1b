"""The learned association end to end on a tiny generated set: bindings give labelled graphs from
the C++ core, training lowers the loss, the exported TorchScript runs in the C++ classifier with
the same outputs as in Python, and the tracker CLI tracks with it."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import REPO_ROOT, ogr3mot_binary
from fake_models import IntClasses, TensorOutput
from ogr3mot_tools.ensemble import member_networks, write_ensemble
from ogr3mot_tools.nmp import LinearRelu, NmpNetwork, graph_tensors
from ogr3mot_tools.sequence import write_sequence
from ogr3mot_tools.synthetic import SceneConfig, generate_scene
from ogr3mot_tools.graph_shards import FIELDS, load_shard, save_shard
from ogr3mot_tools.training import TrainingConfig, export, model_from_checkpoint, rescript, save_checkpoint, train

CONFIG = REPO_ROOT / "config" / "tracker.yaml"


def bindings():
    import ogr3mot_py as module  # built by scripts/test.sh, on PYTHONPATH from devel/setup.bash

    return module


@pytest.fixture(scope="module")
def scenes(tmp_path_factory) -> list[Path]:
    folder = tmp_path_factory.mktemp("scenes")
    paths = []
    for seed in range(2):
        path = folder / f"scene-{seed}.json"
        write_sequence(generate_scene(f"scene-{seed}", 500 + seed, SceneConfig(duration_s=8.0, objects=15)), path)
        paths.append(path)
    return paths


def test_graphs_and_labels_come_from_the_cpp_core(scenes) -> None:
    py = bindings()
    graphs = py.generate_graphs(str(scenes[0]), str(CONFIG))
    assert len(graphs) == 16  # one graph per frame
    g = graphs[8]
    assert g["num_frames"] == 3
    assert g["detection_features"].shape[1] == py.DETECTION_FEATURE_DIM == 19
    assert g["track_features"].shape[1] == py.TRACK_FEATURE_DIM
    # Labels follow the ground truth ids of the same graph.
    gt = g["detection_gt"]
    np.testing.assert_array_equal(g["label_detection"], (gt >= 0).astype(np.float32))
    same = (gt[g["detection_edge_source"]] == gt[g["detection_edge_target"]]) & (gt[g["detection_edge_source"]] >= 0)
    np.testing.assert_array_equal(g["label_detection_edge"], same.astype(np.float32))
    track_gt = g["track_gt"][g["track_node_track"][g["track_edge_track_node"]]]
    np.testing.assert_array_equal(g["label_track_edge"],
                                  ((track_gt == gt[g["track_edge_detection"]]) & (track_gt >= 0)).astype(np.float32))
    assert len(g["track_gt"]) > 0 and g["label_track_edge"].sum() > 0


def test_augmentations_are_seeded_and_change_the_graphs(scenes) -> None:
    py = bindings()
    plain = py.generate_graphs(str(scenes[0]), str(CONFIG))
    strong = py.Augmentation(drop_detection=0.3, position_noise=0.5, end_object=0.5, drop_track=0.5, seed=4)
    a = py.generate_graphs(str(scenes[0]), str(CONFIG), strong)
    b = py.generate_graphs(str(scenes[0]), str(CONFIG), strong)
    assert all(np.array_equal(x["detection_features"], y["detection_features"]) for x, y in zip(a, b))
    assert sum(len(g["detection_features"]) for g in a) < sum(len(g["detection_features"]) for g in plain)
    assert sum(len(g["track_gt"]) for g in a) < sum(len(g["track_gt"]) for g in plain)


def test_training_lowers_the_loss_and_the_export_runs_identically_in_cpp(scenes, tmp_path) -> None:
    py = bindings()
    graphs = [g for path in scenes for g in py.generate_graphs(str(path), str(CONFIG))]
    config = TrainingConfig(iterations=2, epochs=3, batch_size=8, seed=1)
    torch.manual_seed(1)
    model, log = train(NmpNetwork(iterations=2, use_velocity=True), lambda epoch: graphs, config)
    assert log.history[-1] < log.history[0]
    first, last = log.head_metrics[0], log.head_metrics[-1]
    assert last["detection_edge"]["accuracy"] > first["detection_edge"]["accuracy"]

    path = tmp_path / "model.pt"
    export(model, path, config, {"test": True}, log)
    sidecar = json.loads(path.with_suffix(".json").read_text())
    assert sidecar["iterations"] == 2 and sidecar["history"] == log.history
    cpp = py.NmpClassifier(str(path), "cpu", 3, True)
    assert cpp.compute_device == "cpu"
    # Asking for the GPU without one runs on the CPU, and says so.
    on_gpu = py.NmpClassifier(str(path), "cuda", 3, True).compute_device
    assert on_gpu.startswith("cuda:0 (") if torch.cuda.is_available() else on_gpu == "cpu"
    for g in graphs[5:9]:
        with torch.no_grad():
            expected = [x.numpy() for x in model(*graph_tensors(g))]
        got = cpp.classify(g)
        for name, reference in zip(("detection", "detection_edge", "track_edge"), expected):
            np.testing.assert_allclose(got[name], reference, atol=1e-5, rtol=0)

    # The tracker CLI runs with it; a model trained for other settings is refused with a reason.
    results = tmp_path / "results.json"
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(CONFIG), "--classifier", "nmp", "--model",
                          str(path), "--device", "cuda", "--quiet", "--output", str(results), str(scenes[0])],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert len(json.loads(results.read_text())["results"]) == 16
    with pytest.raises(py.ModelLoadError, match="trained with T = 3, configured T = 4"):
        py.NmpClassifier(str(path), "cpu", 4, True)
    with pytest.raises(py.ModelLoadError, match="trained with velocity features, configured without"):
        py.NmpClassifier(str(path), "cpu", 3, False)


def test_a_model_trained_with_and_without_velocities_runs_on_a_detector_without_them(scenes, tmp_path) -> None:
    from ogr3mot_tools.synthetic import DetectorModel
    from ogr3mot_tools.training import GraphRecipe, graph_sources

    py = bindings()
    blind = tmp_path / "blind.json"
    write_sequence(generate_scene("blind", 600, SceneConfig(duration_s=8.0, objects=15,
                                                            detector=DetectorModel(has_velocity=False))), blind)
    mixed = graph_sources([scenes[0], blind], GraphRecipe(CONFIG))
    assert mixed["use_velocity"] and mixed["velocity_optional"]
    assert not graph_sources(scenes, GraphRecipe(CONFIG))["velocity_optional"]

    graphs = [g for path in (scenes[0], blind) for g in py.generate_graphs(str(path), str(CONFIG))]
    config = TrainingConfig(iterations=1, epochs=1, batch_size=8, seed=3)
    model, _ = train(NmpNetwork(iterations=1, velocity_optional=mixed["velocity_optional"]),
                     lambda epoch: graphs, config)
    path = tmp_path / "mixed.pt"
    export(model, path, config, mixed)
    for configured_velocity in (True, False):  # a detection without velocity has zero features either way
        py.NmpClassifier(str(path), "cpu", 3, configured_velocity)
    results = tmp_path / "results.json"
    run = subprocess.run([str(ogr3mot_binary()), "--config", str(CONFIG), "--classifier", "nmp", "--model",
                          str(path), "--quiet", "--output", str(results), str(blind)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert len(json.loads(results.read_text())["results"]) == 16

    # Optional velocity is one way only: a model trained without velocities never gets them.
    export(NmpNetwork(iterations=1, use_velocity=False), tmp_path / "blind.pt", config, {})
    with pytest.raises(py.ModelLoadError, match="trained without velocity features, configured with"):
        py.NmpClassifier(str(tmp_path / "blind.pt"), "cpu", 3, True)


def test_shards_keep_the_graphs_and_an_interrupted_training_resumes_identically(scenes, tmp_path) -> None:
    py = bindings()
    graphs = [g for path in scenes for g in py.generate_graphs(str(path), str(CONFIG))]
    save_shard(graphs, tmp_path / "epoch-0.npz")
    loaded = load_shard(tmp_path / "epoch-0.npz")
    assert len(loaded) == len(graphs)
    for made, read in zip(graphs, loaded):
        for name in FIELDS:
            np.testing.assert_array_equal(np.asarray(made[name]).reshape(-1), read[name].reshape(-1))

    def run(epochs: int, folder: Path):
        config = TrainingConfig(iterations=1, epochs=epochs, batch_size=8, seed=2)
        torch.manual_seed(2)
        return train(NmpNetwork(iterations=1), lambda epoch: loaded, config, checkpoints=folder), config

    (straight, straight_log), _ = run(2, tmp_path / "straight")
    run(1, tmp_path / "broken")  # stops after one epoch
    (resumed, resumed_log), resumed_config = run(2, tmp_path / "broken")
    assert resumed_log.history == pytest.approx(straight_log.history, abs=1e-6)
    for (name, a), b in zip(straight.state_dict().items(), resumed.state_dict().values()):
        torch.testing.assert_close(a, b, msg=name)
    log = (tmp_path / "broken" / "training_log.csv").read_text().splitlines()
    assert len(log) == 3 and log[0].startswith("epoch,loss,detection_accuracy")

    # A final checkpoint exports elsewhere to the same model, with its provenance inside.
    save_checkpoint(tmp_path / "final.pt", resumed, None, resumed_config, resumed_log, {"frame_rate_hz": 2.0})
    model, config, log, sources = model_from_checkpoint(tmp_path / "final.pt")
    assert config == resumed_config and log == resumed_log
    export(model, tmp_path / "model.pt", config, sources, log)
    info = json.loads(torch.jit.load(str(tmp_path / "model.pt")).training_info)
    assert info["frame_rate_hz"] == 2.0 and info["iterations"] == 1 and info["commit"]
    cpp = py.NmpClassifier(str(tmp_path / "model.pt"), "cpu", 3, True)
    with torch.no_grad():
        expected = resumed(*graph_tensors(loaded[6]))
    np.testing.assert_allclose(cpp.classify(loaded[6])["track_edge"], expected[2].numpy(), atol=1e-5, rtol=0)


def test_an_ensemble_scores_the_mean_of_its_members_in_cpp(scenes, tmp_path) -> None:
    py = bindings()
    paths = []
    for seed in (1, 2):
        torch.manual_seed(seed)
        paths.append(tmp_path / f"member{seed}.pt")
        export(NmpNetwork(iterations=1), paths[-1], TrainingConfig(iterations=1, seed=seed), {"seed": seed})
    write_ensemble(paths, tmp_path / "ensemble.pt")
    # One description inside the model and beside it: the members by file name, the shared
    # settings at the top as any model's.
    info = json.loads(torch.jit.load(str(tmp_path / "ensemble.pt")).training_info)
    assert info == json.loads((tmp_path / "ensemble.json").read_text())
    assert [m["file"] for m in info["ensemble_of"]] == ["member1.pt", "member2.pt"]
    assert info["iterations"] == 1 and "history" not in info
    cpp = py.NmpClassifier(str(tmp_path / "ensemble.pt"), "cpu", 3, True)  # its weights digest checked
    members = [torch.jit.load(str(path)).eval() for path in paths]
    for g in py.generate_graphs(str(scenes[1]), str(CONFIG))[4:8]:
        with torch.no_grad():
            scores = [member(*graph_tensors(g)) for member in members]
        got = cpp.classify(g)
        for k, name in enumerate(("detection", "detection_edge", "track_edge")):
            mean = ((scores[0][k] + scores[1][k]) / 2).numpy()
            np.testing.assert_allclose(got[name], mean, atol=1e-5, rtol=0)
    # The stacked weights are the members' own: each comes back out of the file unchanged.
    for member, recovered in zip(members, member_networks(torch.jit.load(str(tmp_path / "ensemble.pt")))):
        assert recovered.state_dict().keys() == member.state_dict().keys()
        assert all(torch.equal(recovered.state_dict()[n], v) for n, v in member.state_dict().items())

    # Members made for other tracker settings or of another network do not make one model.
    export(NmpNetwork(iterations=1, window_frames=4), tmp_path / "t4.pt", TrainingConfig(iterations=1), {})
    with pytest.raises(ValueError, match="window_frames"):
        write_ensemble([paths[0], tmp_path / "t4.pt"], tmp_path / "mixed.pt")
    export(NmpNetwork(iterations=1, node_self_input=True), tmp_path / "self.pt", TrainingConfig(iterations=1), {})
    with pytest.raises(ValueError, match="node_self_input"):
        write_ensemble([paths[0], tmp_path / "self.pt"], tmp_path / "mixed.pt")
    with pytest.raises(ValueError, match="itself an ensemble"):
        write_ensemble([paths[0], tmp_path / "ensemble.pt"], tmp_path / "nested.pt")


SHIPPED_MODELS = sorted((REPO_ROOT / "models").glob("*.pt"))
SINGLE_MODELS = [m for m in SHIPPED_MODELS if "ensemble_of" not in json.loads(m.with_suffix(".json").read_text())]


def networks_of(model: Path) -> list:
    """A shipped file's scripted networks with their descriptions: an ensemble's members, or the
    file itself."""
    shipped = torch.jit.load(str(model)).eval()
    info = json.loads(model.with_suffix(".json").read_text())
    if "ensemble_of" not in info:
        return [(shipped, info)]
    return list(zip(member_networks(shipped), info["ensemble_of"]))


def test_the_two_default_models_are_shipped_with_their_metadata() -> None:
    assert {"kitti.pt", "synthetic.pt"} <= {m.name for m in SHIPPED_MODELS}
    for model in SHIPPED_MODELS:
        info = json.loads(model.with_suffix(".json").read_text())
        assert info["frame_rate_hz"] > 0 and info["sequences"] and info["commit"] and info["stage"] in (1, 2)


@pytest.mark.parametrize("model", SHIPPED_MODELS, ids=lambda path: path.name)
def test_every_committed_model_loads_and_runs_in_cpp_as_in_python(model, scenes) -> None:
    py = bindings()
    info = json.loads(model.with_suffix(".json").read_text())
    graphs = py.generate_graphs(str(scenes[1]), str(REPO_ROOT / info["config"]))
    cpp = py.NmpClassifier(str(model), "cpu", info["window_frames"], info["use_velocity"])
    python_model = torch.jit.load(str(model)).eval()
    for g in graphs[4:8]:
        with torch.no_grad():
            expected = [x.numpy() for x in python_model(*graph_tensors(g))]
        got = cpp.classify(g)
        for name, reference in zip(("detection", "detection_edge", "track_edge"), expected):
            assert len(got[name]) == len(reference) and np.all((0.0 <= got[name]) & (got[name] <= 1.0))
            np.testing.assert_allclose(got[name], reference, atol=1e-5, rtol=0)


@pytest.mark.parametrize("model", SHIPPED_MODELS, ids=lambda path: path.name)
def test_the_inference_forward_gives_the_shipped_models_scores(model, scenes) -> None:
    # Today's forward runs the classifier heads after the last iteration only and skips that
    # iteration's track-node update; a file scripted on an older forward (heads after every
    # iteration and every update) gives the same scores with the same weights. An ensemble's
    # members are checked one by one.
    config = json.loads(model.with_suffix(".json").read_text())["config"]
    graphs = bindings().generate_graphs(str(scenes[1]), str(REPO_ROOT / config))
    for shipped, info in networks_of(model):
        network = NmpNetwork(iterations=info["iterations"], window_frames=info["window_frames"],
                             use_velocity=info["use_velocity"], use_track_nodes=info.get("use_track_nodes", True),
                             node_self_input=info.get("node_self_input", False))
        network.load_state_dict(shipped.state_dict())
        scripted = torch.jit.script(network.eval())
        for g in graphs[4:8]:
            with torch.no_grad():
                for got, expected in zip(scripted(*graph_tensors(g)), shipped(*graph_tensors(g))):
                    torch.testing.assert_close(got, expected, atol=1e-5, rtol=0)


def test_the_fused_inference_layer_computes_relu_of_linear_and_trains_as_one() -> None:
    layer = LinearRelu(5, 4)
    x = torch.randn(7, 5, requires_grad=True)
    reference = torch.relu(torch.nn.functional.linear(x, layer.weight, layer.bias))
    layer(x).sum().backward()  # training: linear, then ReLU, with autograd
    assert x.grad is not None and layer.weight.grad is not None
    with torch.no_grad():
        torch.testing.assert_close(torch.jit.script(layer.eval())(x), reference, atol=1e-6, rtol=0)
        assert layer(torch.empty(0, 5)).shape == (0, 4)


@pytest.mark.parametrize("model", SINGLE_MODELS, ids=lambda path: path.name)
def test_a_rescripted_shipped_model_keeps_its_weights_and_gives_its_scores_in_cpp(model, scenes, tmp_path) -> None:
    # The shipped files predate the fused layers: scripted again, their weights run on today's
    # forward, in C++ (frozen and optimised for inference on the CPU) as in Python.
    rescripted = tmp_path / model.name
    network = rescript(model, rescripted)
    shipped = torch.jit.load(str(model)).eval()
    assert torch.jit.load(str(rescripted)).weights_sha256 == network.weights_sha256
    info = json.loads(model.with_suffix(".json").read_text())
    py = bindings()
    cpp = py.NmpClassifier(str(rescripted), "cpu", info["window_frames"], info["use_velocity"])
    for g in py.generate_graphs(str(scenes[1]), str(REPO_ROOT / info["config"]))[4:8]:
        with torch.no_grad():
            expected = [x.numpy() for x in shipped(*graph_tensors(g))]
        got = cpp.classify(g)
        for name, reference in zip(("detection", "detection_edge", "track_edge"), expected):
            np.testing.assert_allclose(got[name], reference, atol=1e-5, rtol=0)


def test_a_torchscript_file_that_is_not_an_nmp_model_is_refused(tmp_path) -> None:
    py = bindings()
    path = tmp_path / "other.pt"
    torch.jit.script(torch.nn.Linear(2, 2)).save(str(path))
    with pytest.raises(py.ModelLoadError, match="no 'feature_schema_version' attribute"):
        py.NmpClassifier(str(path), "cpu", 3, True)
    with pytest.raises(py.ModelLoadError, match="does not exist"):
        py.NmpClassifier(str(tmp_path / "missing.pt"), "cpu", 3, True)


def test_models_of_the_wrong_shape_are_refused_at_load_with_the_file_named(tmp_path) -> None:
    py = bindings()
    path = tmp_path / "tensor_output.pt"
    torch.jit.script(TensorOutput()).save(str(path))
    with pytest.raises(py.ModelLoadError, match=f"model '{path}' fails on an empty graph: the NMP model's "
                                                "output is a Tensor, not a tuple of 3 tensors"):
        py.NmpClassifier(str(path), "cpu", 3, True)
    path = tmp_path / "int_classes.pt"
    torch.jit.script(IntClasses()).save(str(path))
    with pytest.raises(py.ModelLoadError, match=f"model '{path}': attribute 'classes' has the wrong type \\(Int\\)"):
        py.NmpClassifier(str(path), "cpu", 3, True)
