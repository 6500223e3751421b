"""Regression (found by the mutation test): a built-in argument bound to ``{ID}`` or ``{name}`` is rejected by
validation with its line, not by py_trees' builder ("Key 'ID' not found in remapping table")."""

import pytest

import bt_disasm.behaviours as behaviours
from bt_disasm.treefile import TreeFileError, load_tree


@pytest.mark.parametrize("key", ["ID", "name"])
def test_tree_attribute_names_are_not_ports(tmp_path, key):
    f = tmp_path / "t.yaml"
    f.write_text(
        "trees:\n"
        "  Main:\n"
        "    Retry:\n"
        f'      num_failures: "{{{key}}}"\n'
        "      child: {WaitSim: {seconds: 1}}\n"
    )
    with pytest.raises(TreeFileError) as e:
        load_tree(f, ["ur10_1"], behaviours.registry())
    msgs = [str(d) for d in e.value.errors]
    assert any(f"{f}:4:" in m and "not a port of tree 'Main'" in m for m in msgs), msgs
    assert not any("py_trees could not build" in m for m in msgs)
