"""TorchScript modules that look like NMP models to the C++ loader but are not (load-error tests).
(No `from __future__ import annotations`: TorchScript 1.13 needs real annotations.)"""
from typing import List

import torch
from ogr3mot_tools.nmp import CLASSES


class NotQuiteNmp(torch.nn.Module):
    """The attributes the C++ loader reads, with a forward that is not the NMP network's."""

    feature_schema_version: int
    window_frames: int
    iterations: int
    use_velocity: bool

    def __init__(self) -> None:
        super().__init__()
        self.feature_schema_version = 1
        self.window_frames = 3
        self.iterations = 0
        self.use_velocity = True


class TensorOutput(NotQuiteNmp):
    classes: List[str]

    def __init__(self) -> None:
        super().__init__()
        self.classes = list(CLASSES)

    def forward(self, d: torch.Tensor, t: torch.Tensor, de: torch.Tensor, te: torch.Tensor, s: torch.Tensor,
                g: torch.Tensor, tt: torch.Tensor, td: torch.Tensor) -> torch.Tensor:
        return d.sum(1)


class IntClasses(NotQuiteNmp):
    classes: int  # a list of class names in a real model

    def __init__(self) -> None:
        super().__init__()
        self.classes = 7

    def forward(self, d: torch.Tensor) -> torch.Tensor:
        return d

