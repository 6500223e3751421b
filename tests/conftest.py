import pytest
import py_trees

from bt_disasm.sim.camera import RGBDCamera

# every frame a camera reuses in a test episode is rendered anyway and compared pixel by pixel: reuse must never
# change what perception sees (it costs what the frames cost without reuse)
RGBDCamera.VERIFY_REUSE = True


@pytest.fixture(autouse=True)
def _clean_blackboard():
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()
