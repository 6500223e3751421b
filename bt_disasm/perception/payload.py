"""What weighs on the cup says which class a held object is, where perception's class cannot be right.

Why: a look at the bottom cell of a stack found a 4 x 3 cm "plate" on the cell's face and nothing else; the cup
came down on it, sealed on the cell, and the cell went into the plate bin (a ten-cell stack,
tests/data/user_packs/tall_stacks.yaml; the same on generated:163 with four robots). An arm knows its payload
once it lifts (a UR's payload estimate from its joint torques): a 0.30 kg object is no 0.05 kg plate. The
weights each class may have come from the pack file (its objects' masses: the product's bill of materials),
widened by a tolerance for the estimate's error; the class changes only when the payload rules the perceived
class out and leaves exactly one other.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ClassWeights:
    """Per class, the lightest and heaviest object of the pack (kg), and the estimate's tolerance."""

    ranges: dict[str, tuple[float, float]]
    tolerance_kg: float
    largest: dict[str, tuple[float, float]]  # per class, the longest and the widest side of its objects (m)

    @classmethod
    def from_pack(cls, pack, tolerance_kg: float) -> ClassWeights:
        ranges: dict[str, tuple[float, float]] = {}
        largest: dict[str, tuple[float, float]] = {}
        for o in pack.objects:
            lo, hi = ranges.get(o.object_class, (o.mass, o.mass))
            ranges[o.object_class] = (min(lo, o.mass), max(hi, o.mass))
            long_m, short_m = max(o.footprint), min(o.footprint)
            was = largest.get(o.object_class, (0.0, 0.0))
            largest[o.object_class] = (max(was[0], long_m), max(was[1], short_m))
        return cls(ranges, tolerance_kg, largest)

    def fits(self, object_class: str, kg: float) -> bool:
        """Can a payload of ``kg`` be an object of ``object_class``? (A class the pack has none of: no.)"""
        r = self.ranges.get(object_class)
        return r is not None and r[0] - self.tolerance_kg <= kg <= r[1] + self.tolerance_kg

    def weighed_class(self, perceived: str, kg: float) -> str | None:
        """The class a payload of ``kg`` says the held object is, where it cannot be ``perceived``: the one
        class it fits. None when it fits ``perceived``, or fits no class or several (the weight cannot tell)."""
        if self.fits(perceived, kg):
            return None
        fitting = [c for c in self.ranges if self.fits(c, kg)]
        return fitting[0] if len(fitting) == 1 else None
