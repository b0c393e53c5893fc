"""The simulator's ground truth, as the few parts that may see it use it.

Only the simulator itself, its simulated sensors (encoder, VLM) and the benchmark
grader may hold a :class:`GroundTruth`. The map, grounding and every policy work from
frames and text alone; a test checks that they never import this module.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from clue.world.scene import SceneObject

FLOOR_ID, WALL_ID = 0, 1  # instance ids of the background; objects are 2 + index,
# then floor areas (2 + n_objects + k)


@dataclass(frozen=True)
class ObjectState:
    name: str
    category: str
    position: NDArray[np.float64]  # (3,) base centre in the map frame
    yaw: float
    held: bool
    covered_by: str | None  # the occluder covering it right now, if any


class GroundTruth(Protocol):
    @property
    def instance_names(self) -> list[str]:
        """Name of each instance id: ["floor", "wall", <objects in scene order>, <areas>]."""
        ...

    @property
    def instance_appearance(self) -> list[str]:
        """What a camera-level encoder sees for each instance id (same indexing)."""
        ...

    @property
    def n_objects(self) -> int:
        """Instance ids 2 .. 2 + n_objects - 1 are objects; higher ids are floor areas."""
        ...

    def object(self, name: str) -> SceneObject: ...

    def state(self, name: str) -> ObjectState: ...

    def held_object(self) -> str | None: ...

    def object_near(self, xy: NDArray[np.float64], radius: float = 1.0,
                    z: float | None = None) -> str | None:
        """The object whose footprint is nearest to ``xy`` within ``radius`` metres (of
        several about as near, the one nearest the height ``z``)."""
        ...
