"""The training/evaluation interpreter has what setup.sh promises: pinned numpy/pandas, the
official devkit's tracking evaluation, torch able to script the ops NMP uses, and ROS Python."""
import importlib

import numpy
import pandas
import torch


def test_pinned_versions() -> None:
    assert int(numpy.__version__.split(".")[0]) < 2
    assert pandas.__version__.startswith("2.")
    assert importlib.metadata.version("nuscenes-devkit") == "1.2.0"
    assert importlib.metadata.version("motmetrics") == "1.4.0"


def test_devkit_tracking_evaluation_imports() -> None:
    from nuscenes.eval.common.config import config_factory
    from nuscenes.eval.tracking.evaluate import TrackingEval  # noqa: F401 (the import is the test)

    config = config_factory("tracking_nips_2019")
    assert set(config.tracking_names) == {
        "bicycle", "bus", "car", "motorcycle", "pedestrian", "trailer", "truck"}


def test_trackeval_imports_with_numpy_1() -> None:
    import trackeval  # noqa: F401 (the import is the test)
    from trackeval.metrics import HOTA, Identity  # noqa: F401 (the import is the test)


def test_ros_python_and_torch_share_one_interpreter() -> None:
    import rosbag  # noqa: F401 (the import is the test)
    import rospy  # noqa: F401 (the import is the test)

    major, minor = (int(part) for part in torch.__version__.split(".")[:2])
    assert (major, minor) >= (1, 13)


def test_torchscript_index_add_round_trip(tmp_path) -> None:
    class SegmentSum(torch.nn.Module):
        def forward(self, values: torch.Tensor, segment: torch.Tensor, n: int) -> torch.Tensor:
            out = torch.zeros(n, values.size(1), dtype=values.dtype)
            return out.index_add_(0, segment, values)

    scripted = torch.jit.script(SegmentSum())
    path = tmp_path / "segment_sum.pt"
    scripted.save(str(path))
    loaded = torch.jit.load(str(path))
    values = torch.arange(12, dtype=torch.float32).reshape(6, 2)
    segment = torch.tensor([0, 1, 1, 3, 0, 3])
    out = loaded(values, segment, 4)
    expected = torch.tensor([[8.0, 10.0], [6.0, 8.0], [0.0, 0.0], [16.0, 18.0]])
    assert torch.equal(out, expected)
