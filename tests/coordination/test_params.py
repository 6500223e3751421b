"""CoordinationParams: one typed set; a cell file's coordination block overrides it by name, and a wrong
name or value is refused with the nearest known name."""

import pytest

from bt_disasm.config import ConfigError, load_cell
from bt_disasm.coordination import CoordinationParams


def test_overrides_by_name_and_defaults_otherwise():
    p = CoordinationParams.from_mapping({"yield_weight": 1, "stall_s": 30.0})
    assert p.yield_weight == 1.0 and p.stall_s == 30.0 and p.blocked_hold_s == CoordinationParams().blocked_hold_s


@pytest.mark.parametrize(
    "block, message",
    [
        ({"yeild_weight": 1.0}, "did you mean 'yield_weight'"),
        ({"stall_s": -1}, "stall_s should be a finite number >= 0"),
        ({"stall_s": 0}, "stall_s should be > 0"),
        ({"crowd_weight": True}, "crowd_weight should be a finite number"),
        ({"reach_fraction": 1.5}, "reach_fraction should be in"),
    ],
)
def test_bad_values_are_refused(block, message):
    with pytest.raises(ValueError, match=message):
        CoordinationParams.from_mapping(block)


def test_a_cell_file_carries_its_coordination_block(tmp_path):
    src = load_cell("ur10_x1").path.read_text()
    good = tmp_path / "cell.yaml"
    good.write_text(src + "coordination: {stall_s: 25, yield_after_s: 2.0}\n")
    cell = load_cell(good)
    assert cell.coordination.stall_s == 25.0 and cell.coordination.yield_after_s == 2.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(src + "coordination: {stal_s: 25}\n")
    with pytest.raises(ConfigError, match="did you mean 'stall_s'"):
        load_cell(bad)
