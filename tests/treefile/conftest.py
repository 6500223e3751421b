"""Dummy PortsMixin leaves and fixtures for the tree-file tests.

No ``from __future__ import annotations`` here: py_trees converts constructor arguments using the
constructor's runtime type hints, and string annotations would leave them as strings.
"""

import textwrap
from collections.abc import Callable
from pathlib import Path

import py_trees
import pytest
from py_trees.ports import BehaviourWithPorts, NoDataAvailable, PortInformation

Status = py_trees.common.Status


# register=False keeps these test doubles out of py_trees' process-global tag registry.
class Writer(BehaviourWithPorts, register=False):
    """Copies its input `value` to its output `out`."""

    INPUT_PORTS = {"value": PortInformation(data_type=str)}
    OUTPUT_PORTS = {"out": PortInformation(data_type=str)}

    def update(self) -> Status:
        self._set_output("out", self.get_input("value"))
        return Status.SUCCESS


class Reader(BehaviourWithPorts, register=False):
    """Remembers what it read from `inp` (None when nothing was there yet)."""

    INPUT_PORTS = {"inp": PortInformation(data_type=str)}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, **kwargs: object) -> None:
        super().__init__(name=name, **kwargs)
        self.seen: str | None = None

    def update(self) -> Status:
        try:
            self.seen = self.get_input("inp")
        except NoDataAvailable:
            self.seen = None
        return Status.SUCCESS


class Measure(BehaviourWithPorts, register=False):
    """Typed inputs (float with a default, int required) and a float output."""

    INPUT_PORTS = {
        "height": PortInformation(data_type=float, default_value=0.5),
        "count": PortInformation(data_type=int),
    }
    OUTPUT_PORTS = {"total": PortInformation(data_type=float)}

    def update(self) -> Status:
        self.got = (self.get_input("height"), self.get_input("count"))
        self._set_output("total", self.got[0] * self.got[1])
        return Status.SUCCESS


class Wait(BehaviourWithPorts, register=False):
    """A leaf with a plain constructor argument (not a port)."""

    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def __init__(self, name: str, seconds: float, **kwargs: object) -> None:
        super().__init__(name=name, **kwargs)
        self.seconds = seconds

    def update(self) -> Status:
        return Status.SUCCESS


class Fail(BehaviourWithPorts, register=False):
    """Always fails."""

    INPUT_PORTS: dict[str, PortInformation] = {}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> Status:
        return Status.FAILURE


REGISTRY = {"Writer": Writer, "Reader": Reader, "Measure": Measure, "Wait": Wait, "Fail": Fail}


@pytest.fixture(autouse=True)
def clean_blackboard() -> None:
    """The py_trees blackboard is process-global: start every test empty."""
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture
def registry() -> dict[str, type]:
    return dict(REGISTRY)


@pytest.fixture
def write(tmp_path: Path) -> Callable[[str, str], Path]:
    """Write a dedented tree file under tmp_path and return its path."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text).lstrip("\n"))
        return path

    return _write


def _line_of(path: Path, marker: str, nth: int = 1) -> int:
    hits = [i for i, line in enumerate(path.read_text().splitlines(), start=1) if marker in line]
    return hits[nth - 1]


@pytest.fixture
def line_of() -> Callable[..., int]:
    """``line_of(path, marker, nth=1)``: 1-based line of the nth line containing *marker*."""
    return _line_of
