"""The training recipe of the learned tracker (issue 14): decoupled weight decay, and stage-one
graphs whose tracks look like the tracks the tracker really holds (no label shortcut through
track edges), measured against the heuristic tracker's inference graphs of the same scenes."""
from __future__ import annotations

import argparse
from pathlib import Path

import pytest
import torch
from conftest import REPO_ROOT
from ogr3mot_tools.nmp import DETECTION_EDGE_DIM, TRACK_DIM, TRACK_EDGE_DIM, NmpNetwork
from ogr3mot_tools.sequence import write_sequence
from ogr3mot_tools.shortcut import shortcut_statistics
from ogr3mot_tools.synthetic import DetectorModel, SceneConfig, generate_scene
from ogr3mot_tools.training import (GraphRecipe, TrainingConfig, add_graph_arguments, batch_loss, class_weights,
                                    collate, element_weights, epoch_graphs, graph_recipe, make_optimiser,
                                    prior_weights, scheduled_rate, train)

CONFIG = REPO_ROOT / "config" / "tracker.yaml"


def zero_gradient_step(config: TrainingConfig) -> tuple[dict, dict]:
    torch.manual_seed(0)
    model = NmpNetwork(iterations=1)
    before = {name: p.detach().clone() for name, p in model.named_parameters()}
    optimiser = make_optimiser(model, config)
    for p in model.parameters():
        p.grad = torch.zeros_like(p)
    optimiser.step()
    return before, {name: p.detach() for name, p in model.named_parameters()}


def test_decoupled_weight_decay_multiplies_each_weight_by_one_minus_lr_wd() -> None:
    config = TrainingConfig(learning_rate=5e-4, weight_decay=0.01)
    assert config.decoupled_weight_decay  # the default
    before, after = zero_gradient_step(config)
    factor = 1.0 - config.learning_rate * config.weight_decay
    for name, weight in before.items():
        assert torch.equal(after[name], weight * factor), name


def test_coupled_weight_decay_is_the_adam_step_on_an_l2_gradient() -> None:
    # Adam divides the decay gradient wd * w by its own magnitude: every non-zero weight moves by
    # about lr towards zero, whatever its size (what starved the first shipped models).
    before, after = zero_gradient_step(TrainingConfig(decoupled_weight_decay=False))
    weight = before["encode_detection.0.weight"]
    moved = (weight - after["encode_detection.0.weight"]).abs()
    nonzero = weight.abs() > 1e-3
    assert torch.allclose(moved[nonzero], torch.full_like(moved[nonzero], 5e-4), rtol=1e-3)


def one_hot_graph(classes: list[int]) -> dict:
    """Detections of the given classes (CLASSES indices) and one edge from each to the first."""
    features = torch.zeros(len(classes), 19)
    for row, c in enumerate(classes):
        features[row, 10 + c] = 1.0
    n = len(classes)
    return {"detection_features": features.numpy(), "track_features": torch.zeros(0, TRACK_DIM).numpy(),
            "detection_edge_features": torch.rand(n - 1, DETECTION_EDGE_DIM).numpy(),
            "track_edge_features": torch.zeros(0, TRACK_EDGE_DIM).numpy(),
            "detection_edge_source": torch.arange(1, n).numpy(), "detection_edge_target": torch.zeros(n - 1).numpy(),
            "track_edge_track_node": torch.zeros(0).numpy(), "track_edge_detection": torch.zeros(0).numpy(),
            "label_detection": torch.ones(n).numpy(), "label_detection_edge": torch.zeros(n - 1).numpy(),
            "label_track_edge": torch.zeros(0).numpy()}


def test_class_weights_favour_rare_classes_and_average_one_per_detection() -> None:
    car, pedestrian = 2, 4
    classes = [car] * 9 + [pedestrian]
    weights = class_weights([one_hot_graph(classes)], power=1.0)
    assert weights[pedestrian] / weights[car] == pytest.approx(9.0)
    assert sum(weights[c] for c in classes) / len(classes) == pytest.approx(1.0)
    assert weights[0] == 1.0  # absent class
    assert class_weights([one_hot_graph(classes)], power=0.0)[car] == pytest.approx(1.0)


def test_balanced_loss_weighs_each_element_by_its_class() -> None:
    # One detection per class pair; with weights, the loss is the weighted sum of the same terms.
    torch.manual_seed(1)
    model = NmpNetwork(iterations=0)
    inputs, labels = collate([one_hot_graph([2, 4, 4])])
    plain = batch_loss(model, inputs, labels, TrainingConfig())
    unit = batch_loss(model, inputs, labels, TrainingConfig(), [1.0] * 7)
    doubled = batch_loss(model, inputs, labels, TrainingConfig(), [2.0] * 7)
    assert torch.allclose(plain, unit) and torch.allclose(doubled, 2 * plain)


def test_prior_weights_give_every_class_the_pooled_positive_rate() -> None:
    car, pedestrian = 2, 4
    graph = one_hot_graph([car] * 10 + [pedestrian] * 10)
    graph["label_detection"] = torch.tensor([1.0] * 8 + [0.0] * 2 + [1.0] + [0.0] * 9).numpy()  # 80 % / 10 %
    inputs, labels = collate([graph])
    weights = element_weights(inputs, labels, (), prior_weights([graph], power=1.0))[0]
    for rows in (slice(0, 10), slice(10, 20)):
        weighted_rate = (weights[rows] * labels[0][rows]).sum() / weights[rows].sum()
        assert float(weighted_rate) == pytest.approx(9 / 20)  # the pooled rate
    assert float(weights.mean()) == pytest.approx(1.0)
    unchanged = element_weights(inputs, labels, (), prior_weights([graph], power=0.0))[0]
    assert torch.allclose(unchanged, torch.ones(20))
    # Detection edges are all negative for both classes: nothing to balance.
    assert torch.allclose(element_weights(inputs, labels, (), prior_weights([graph], 1.0))[1], torch.ones(19))


def test_a_prior_balanced_run_records_its_weights_in_the_log() -> None:
    graph = one_hot_graph([2, 2, 4, 4])
    graph["label_detection"] = torch.tensor([1.0, 0.0, 0.0, 0.0]).numpy()
    config = TrainingConfig(iterations=1, epochs=1, batch_size=1, prior_balance_power=1.0)
    _, log = train(NmpNetwork(iterations=1), lambda epoch: [graph], config)
    assert len(log.prior_weights) == 3 and log.prior_weights[0][2] == pytest.approx([1.5, 0.5])


def test_cosine_schedule_falls_from_the_rate_to_zero() -> None:
    config = TrainingConfig(learning_rate=1e-3, lr_schedule="cosine")
    assert scheduled_rate(config, 0.0) == pytest.approx(1e-3)
    assert scheduled_rate(config, 0.5) == pytest.approx(5e-4)
    assert scheduled_rate(config, 0.999) < 1e-8
    assert scheduled_rate(TrainingConfig(learning_rate=1e-3), 0.9) == 1e-3


def averaging_run(epochs: int, average_from: float, checkpoints: Path | None = None,
                  stop_at_epoch: int | None = None) -> dict:
    """One batch per epoch at a constant rate, so the first k steps of runs of any length agree."""
    torch.manual_seed(5)
    graphs = [one_hot_graph([2, 4, 4]), one_hot_graph([2, 2, 3, 4])]

    def graphs_of_epoch(epoch: int) -> list:
        if epoch == stop_at_epoch:
            raise KeyboardInterrupt
        return graphs

    config = TrainingConfig(iterations=1, epochs=epochs, batch_size=2, average_from=average_from, seed=5)
    return train(NmpNetwork(iterations=1), graphs_of_epoch, config, checkpoints=checkpoints)[0].state_dict()


def test_weight_averaging_exports_the_mean_of_the_steps_it_averages(tmp_path) -> None:
    after_three, after_four = averaging_run(3, 1.0), averaging_run(4, 1.0)
    averaged = averaging_run(4, 0.5)  # steps end at progress 0.25, 0.5, 0.75, 1: the last two count
    for name, value in averaged.items():
        torch.testing.assert_close(value, (after_three[name] + after_four[name]) / 2, msg=name)
    assert not torch.equal(averaged["encode_detection.0.weight"], after_four["encode_detection.0.weight"])

    # A run broken after its third epoch resumes with the average it had so far.
    with pytest.raises(KeyboardInterrupt):
        averaging_run(4, 0.5, tmp_path, stop_at_epoch=3)
    resumed = averaging_run(4, 0.5, tmp_path)
    for name, value in averaged.items():
        torch.testing.assert_close(resumed[name], value, msg=name)


def test_node_self_input_gives_isolated_detections_their_own_score() -> None:
    # Two detections, no edges: without self input both get one constant score (Eq. 5).
    torch.manual_seed(3)
    features = torch.randn(2, 19)
    empty_f = [torch.zeros(0, TRACK_DIM), torch.zeros(0, DETECTION_EDGE_DIM), torch.zeros(0, TRACK_EDGE_DIM)]
    empty_i = [torch.zeros(0, dtype=torch.int64)] * 4
    for self_input, differ in ((False, False), (True, True)):
        model = NmpNetwork(iterations=2, node_self_input=self_input).eval()
        with torch.no_grad():
            scores = model(features, *empty_f, *empty_i)[0]
        assert bool(scores[0] != scores[1]) == differ
    scripted = torch.jit.script(NmpNetwork(iterations=1, node_self_input=True))
    assert scripted.node_self_input


@pytest.fixture(scope="module")
def scenes(tmp_path_factory) -> Path:
    """A cluttered detector (as KITTI's PointRCNN: more false than true detections near objects)."""
    folder = tmp_path_factory.mktemp("recipe")
    cluttered = DetectorModel(false_positives_per_frame=12.0, persistent_false_positives=6)
    for seed in range(3):
        config = SceneConfig(duration_s=15.0, objects=20, detector=cluttered)
        write_sequence(generate_scene(f"scene-{seed}", 700 + seed, config), folder / f"scene-{seed}.json")
    return folder


def recipe_arguments(folder: Path, *extra: str) -> GraphRecipe:
    """The recipe that train.py's command line gives (the defaults are the paper's)."""
    parser = argparse.ArgumentParser()
    add_graph_arguments(parser)
    return graph_recipe(parser.parse_args(["--sequences", str(folder), "--config", str(CONFIG), *extra]))


def test_default_training_graphs_carry_no_track_edge_shortcut(scenes) -> None:
    """P(true | track edge) and P(true | no track edge) of the default recipe's training graphs
    are within 0.15 of the heuristic tracker's inference graphs of the same scenes; the paper's
    oracle-driven graphs are not (the shortcut this guards against)."""
    import ogr3mot_py

    files = sorted(scenes.glob("*.json"))
    inference = shortcut_statistics(g for f in files for g in ogr3mot_py.generate_graphs(
        str(f), str(CONFIG), ogr3mot_py.Augmentation(), driver="heuristic"))
    default = shortcut_statistics(epoch_graphs(files, recipe_arguments(scenes), 0))
    oracle = shortcut_statistics(epoch_graphs(files, recipe_arguments(scenes, "--driver", "oracle"), 0))
    print(f"inference {inference}\ndefault {default}\noracle {oracle}")
    assert abs(default.p_true_with_track_edge - inference.p_true_with_track_edge) <= 0.15
    assert abs(default.p_true_without_track_edge - inference.p_true_without_track_edge) <= 0.15
    assert oracle.p_true_with_track_edge - inference.p_true_with_track_edge > 0.15


def test_drop_all_tracks_leaves_graphs_without_tracks_and_drivers_alternate(scenes) -> None:
    import ogr3mot_py

    path = str(sorted(scenes.glob("*.json"))[0])
    emptied = ogr3mot_py.generate_graphs(path, str(CONFIG), ogr3mot_py.Augmentation(drop_all_tracks=1.0, seed=1))
    assert all(len(g["track_gt"]) == 0 and len(g["label_track_edge"]) == 0 for g in emptied)
    assert sum(len(g["detection_features"]) for g in emptied) > 0
    # Off, the random sequence is untouched: the graphs equal those of a plain augmentation.
    plain = ogr3mot_py.Augmentation(drop_track=0.3, seed=5)
    same = ogr3mot_py.Augmentation(drop_track=0.3, seed=5, drop_all_tracks=0.0)
    a, b = (ogr3mot_py.generate_graphs(path, str(CONFIG), x) for x in (plain, same))
    assert [len(g["track_gt"]) for g in a] == [len(g["track_gt"]) for g in b]
    mixed = recipe_arguments(scenes, "--driver", "oracle,heuristic", "--no-augmentation")
    files = sorted(scenes.glob("*.json"))[:2]
    by_file = [ogr3mot_py.generate_graphs(str(f), str(CONFIG), driver=d)
               for f, d in zip(files, ("oracle", "heuristic"))]
    graphs = epoch_graphs(files, mixed, 0)
    expected = [g for graphs_of_file in by_file for g in graphs_of_file]
    assert [len(g["track_gt"]) for g in graphs] == [len(g["track_gt"]) for g in expected]
    with pytest.raises(SystemExit, match="unknown driver"):
        epoch_graphs(files, recipe_arguments(scenes, "--driver", "magic"), 0)
