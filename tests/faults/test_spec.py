"""The fault spec: ``--faults`` text and a cell's ``faults:`` block mean the same, and bad input is refused with
a message that says which part and why (no PyBullet)."""

import pytest

from bt_disasm.config import ConfigError, load_cell
from bt_disasm.faults import FaultSpec, FaultSpecError, RobotDown, merged, robots_down


def test_full_spec_parses_and_prints_back():
    s = FaultSpec.parse("grasp=0.1,slip=0.05,detect=0.1,noise=2,robot_down=ur10_2@60,robot_down=ur10_1@10-40,seed=7")
    assert (s.grasp, s.slip, s.detect, s.noise_mm, s.seed) == (0.1, 0.05, 0.1, 2.0, 7)
    assert s.robot_down == (RobotDown("ur10_2", 60.0), RobotDown("ur10_1", 10.0, 40.0))
    assert s.active
    assert FaultSpec.parse(s.describe()) == s


@pytest.mark.parametrize("text", [None, "", "none", " None "])
def test_no_faults(text):
    s = FaultSpec.parse(text)
    assert s == FaultSpec() and not s.active and s.describe() == "none"


@pytest.mark.parametrize(
    "text, message",
    [
        ("grsp=0.1", "unknown fault 'grsp' (did you mean 'grasp'?)"),
        ("grasp=1.5", "grasp should be a probability in [0, 1], got 1.5"),
        ("detect=-0.1", "detect should be a probability in [0, 1]"),
        ("grasp=abc", "--faults.grasp should be a number, got 'abc'"),
        ("grasp=nan", "should be finite"),
        ("noise=-1", "noise should be a standard deviation in millimetres"),
        ("grasp", "'grasp' should be NAME=VALUE"),
        ("grasp=0.1,grasp=0.2", "'grasp' is given twice"),
        ("robot_down=ur10_2", "should be NAME@T (sim seconds) or NAME@A-B"),
        ("robot_down=ur10_2@-3", "should be >= 0"),
        ("robot_down=ur10_2@40-10", "A <= B"),
        ("robot_down=ur10_2@5,robot_down=ur10_2@9", "names a robot twice"),
        ("seed=1.5", "seed should be an integer"),
    ],
)
def test_bad_text_is_refused_with_its_reason(text, message):
    with pytest.raises(FaultSpecError) as e:
        FaultSpec.parse(text)
    assert message in str(e.value)


def test_a_mapping_refuses_bools_and_unknown_names():
    with pytest.raises(FaultSpecError, match="should be a number, got True"):
        FaultSpec.from_mapping({"grasp": True})
    with pytest.raises(FaultSpecError, match="did you mean 'robot_down'"):
        FaultSpec.from_mapping({"robot_dwn": "ur10_1@3"})
    assert FaultSpec.from_mapping({"robot_down": ["a@1", "b@2"]}).robot_down == (RobotDown("a", 1.0), RobotDown("b", 2.0))


def test_command_line_entries_replace_the_cells_and_none_turns_all_off():
    cell = FaultSpec(grasp=0.2, slip=0.1)
    assert merged(cell, None) == cell
    assert merged(cell, "grasp=0.05,noise=1") == FaultSpec(grasp=0.05, slip=0.1, noise_mm=1.0)
    assert merged(cell, "none") == FaultSpec()


def _cell(tmp_path, block: str):
    src = load_cell("ur10_x1").path.read_text()
    p = tmp_path / "cell.yaml"
    p.write_text(src + "\n" + block)
    return p


def test_a_cells_faults_block(tmp_path):
    cell = load_cell(_cell(tmp_path, "faults: {grasp: 0.1, detect: 0.1, noise_mm: 2, robot_down: [ur10_1@30]}\n"))
    assert cell.faults == FaultSpec(grasp=0.1, detect=0.1, noise_mm=2.0, robot_down=(RobotDown("ur10_1", 30.0),))
    assert load_cell("ur10_x2").faults == FaultSpec()  # shipped cells inject nothing


def test_a_cells_faults_block_with_an_unknown_name_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match=r"cell\.yaml:\d+:\d+: error: unknown key 'grasp_p' in faults \(hint: did you mean 'grasp'\?\)"):
        load_cell(_cell(tmp_path, "faults: {grasp_p: 0.1}\n"))


def test_robots_down_accessor():
    assert robots_down({"faults": {"robots_down": {"ur10_2": 31.2}}}) == {"ur10_2"}
    assert robots_down({"faults": {"robots_down": {}}}) == set()
    assert robots_down({}) == set()


def test_a_run_with_a_bad_faults_option_is_refused_before_anything_is_built(capsys):
    # the message used to come from deep in the episode, without the option it was about
    from bt_disasm.cli import main

    assert main(["run", "--faults", "grasp=2", "--no-rrd", "--quiet"]) == 2
    assert "error: --faults grasp=2: grasp should be a probability in [0, 1], got 2.0" in capsys.readouterr().err
