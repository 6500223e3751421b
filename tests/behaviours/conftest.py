"""Behaviour tests run small trees written for the test (the tree is the test's subject) on a real episode."""

import pytest

from bt_disasm.executor import Episode, RunOptions


@pytest.fixture
def tree_episode(tmp_path):
    """``make(tree_text, cell, time_limit_s)``: an oracle-perception Episode (seed 0) running that tree; the
    test runs and closes it."""

    def make(text: str, cell: str = "ur10_x2", time_limit_s: float = 30.0) -> Episode:
        tree = tmp_path / "t.yaml"
        tree.write_text(text)
        return Episode(RunOptions(tree=str(tree), cell=cell, perception="oracle", seed=0, time_limit_s=time_limit_s))

    return make
