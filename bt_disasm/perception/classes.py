"""The object classes the learned perception's network was trained on: one output channel each.

Why a module of its own: a pack with an object of another class cannot come out right with learned perception
(the network takes it for one of these, or for nothing), and validation says so before a run, without
importing the network's dependencies.
"""

LEARNED_CLASSES = ("battery_top", "screw", "cable", "plate", "battery_module", "leaf_cell")
