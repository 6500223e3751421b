"""A held object's weight against its perceived class (perception.payload): the class changes only when the
weight rules the perceived one out and leaves exactly one other."""

import pytest

from bt_disasm.config import load_pack
from bt_disasm.perception.payload import ClassWeights


@pytest.fixture(scope="module")
def weights() -> ClassWeights:
    return ClassWeights.from_pack(load_pack("nissan_env200"), tolerance_kg=0.1)  # cells 0.3 kg, cables 0.05, module 1.0


def test_ranges_and_largest_sides_come_from_the_pack(weights):
    assert weights.ranges["leaf_cell"] == (0.3, 0.3) and weights.ranges["battery_module"] == (1.0, 1.0)
    assert weights.largest["leaf_cell"] == pytest.approx((0.18, 0.16))
    assert "plate" not in weights.ranges  # the shipped pack has no plate


def test_a_weight_that_fits_the_perceived_class_changes_nothing(weights):
    assert weights.weighed_class("leaf_cell", 0.3) is None
    assert weights.weighed_class("leaf_cell", 0.38) is None  # within the tolerance


def test_a_weight_that_rules_the_class_out_names_the_one_class_it_fits(weights):
    assert weights.weighed_class("cable", 0.3) == "leaf_cell"
    assert weights.weighed_class("plate", 0.3) == "leaf_cell"  # a class the pack has none of fits nothing
    assert weights.weighed_class("leaf_cell", 1.0) == "battery_module"


def test_a_weight_several_classes_fit_or_none_fits_changes_nothing(weights):
    assert weights.weighed_class("leaf_cell", 0.04) is None  # a screw (0.02) or a cable (0.05): cannot tell
    assert weights.weighed_class("leaf_cell", 5.0) is None  # nothing in the pack weighs that
