"""Learned perception: a small RGB-D U-Net trained on rendered, automatically labelled images.

``LearnedPerception(body_classes=None, robot_bodies=...)`` has the interface of ``OraclePerception``
(``.name``, ``.robot_bodies``, ``.detect(image)``). Modules: ``dataset`` (scene generator, on-disk format),
``model`` (network and inputs), ``train``, ``evaluate``, ``infer`` (instances and the perception class).
"""

from __future__ import annotations

from .infer import DEFAULT_WEIGHTS, LearnedPerception

__all__ = ["LearnedPerception", "DEFAULT_WEIGHTS"]
