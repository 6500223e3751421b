"""The episode's garbage-collection setting is raised only inside the block and restored after it."""

import gc

from bt_disasm.gctuning import EPISODE_GEN0_THRESHOLD, fewer_collections


def test_threshold_raised_inside_and_restored_after():
    old = gc.get_threshold()
    try:
        gc.set_threshold(700, 10, 10)
        with fewer_collections():
            assert gc.get_threshold() == (EPISODE_GEN0_THRESHOLD, 10, 10)
        assert gc.get_threshold() == (700, 10, 10)
        gc.set_threshold(50_000, 10, 10)  # a caller's higher setting is kept
        with fewer_collections():
            assert gc.get_threshold() == (50_000, 10, 10)
        try:
            with fewer_collections():
                raise RuntimeError("episode failed")
        except RuntimeError:
            pass
        assert gc.get_threshold() == (50_000, 10, 10)
    finally:
        gc.set_threshold(*old)
