"""A small RGB-D U-Net: per-pixel class logits plus a same-class boundary channel.

Why this design (not YOLO-seg or Mask R-CNN): the scene is a few dozen flat objects seen from ~1 m; what a
vacuum cup needs is an accurate mask per object, not boxes. A fully convolutional net at full resolution
keeps 5-pixel screws intact, runs in a few tens of milliseconds on a 2-core CPU and has no anchors, NMS or
proposal stages to tune. Instances come from one extra channel: the band where two objects *of the same
class* touch in the image (stacked leaf cells, a cell next to its neighbour). Removing that band from the
class mask leaves one connected seed per object; the band is then given back to the nearest seed.

Inputs (5 channels): RGB, metric depth, and the height of every pixel above the table, computed from depth,
the intrinsics and the camera pose (known from forward kinematics). Height makes the classes nearly
separable by geometry, so randomised colours do not confuse the net.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .inputs import IN_CHANNELS, height_map, make_input  # noqa: F401 - the inputs live in numpy; kept importable from here

N_CLASSES = 6  # + background


def _cbr(cin: int, cout: int, k: int = 3, stride: int = 1) -> list[nn.Module]:
    return [nn.Conv2d(cin, cout, k, stride, k // 2, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]


class _Down(nn.Sequential):
    def __init__(self, cin: int, cout: int):
        super().__init__(*_cbr(cin, cout, 3, 2), *_cbr(cout, cout))


class _Up(nn.Module):
    """Upsample the coarse map, concatenate the skip, mix with a 1x1, refine with a 3x3."""

    def __init__(self, cin: int, cskip: int, cout: int):
        super().__init__()
        self.mix = nn.Sequential(*_cbr(cin + cskip, cout, 1), *_cbr(cout, cout))

    def forward(self, x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        x = F.interpolate(x, size=skip.shape[-2:], mode="bilinear", align_corners=False)
        return self.mix(torch.cat([x, skip], 1))


class SegNet(nn.Module):
    """U-Net on scales 1/2 .. 1/16 with a light decoder; logits are computed at 1/2 resolution and
    upsampled bilinearly to the input size. Output (B, 1 + N_CLASSES + 1, H, W): background + class logits,
    then the same-class boundary logit."""

    def __init__(self, width: int = 16):
        super().__init__()
        c = [width, width * 3 // 2, width * 3, width * 4]
        self.width = width
        self.stem = nn.Sequential(*_cbr(IN_CHANNELS, c[0], 3, 2), *_cbr(c[0], c[0]))
        self.e1, self.e2, self.e3 = _Down(c[0], c[1]), _Down(c[1], c[2]), _Down(c[2], c[3])
        self.d2, self.d1, self.d0 = _Up(c[3], c[2], c[2]), _Up(c[2], c[1], c[1] * 4 // 3), _Up(c[1] * 4 // 3, c[0], c[0])
        self.head = nn.Conv2d(c[0], 1 + N_CLASSES + 1, 1)

    def half_logits(self, x: torch.Tensor) -> torch.Tensor:
        """The output at 1/2 resolution (what ``forward`` upsamples)."""
        x0 = self.stem(x)
        x1 = self.e1(x0)
        x2 = self.e2(x1)
        x3 = self.e3(x2)
        return self.head(self.d0(self.d1(self.d2(x3, x2), x1), x0))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.interpolate(self.half_logits(x), size=x.shape[-2:], mode="bilinear", align_corners=False)

