"""Places and frontiers from the robot's own map (issue "Places"): rooms cut at doors,
open ground cut where its floor changes and into bounded tiles, frontier goals a bounded
distance apart that the robot can stand on and reach, path distances round walls, and
the edge of the world (no floor) that is no way on. Synthetic maps with known geometry:
each property is checked against numbers."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest

from clue.grounding.frontiers import compass, frontier_pieces
from clue.grounding.places import PlaceConfig, segment_places
from clue.mapping.encoders.base import Encoder, FeatureImage
from clue.mapping.language_map import LanguageMap, MapConfig
from clue.mapping.voxel_map import VoxelMap
from clue.planning.astar import astar
from clue.planning.distance import distance_at, field_from
from clue.planning.grid import FREE, OCCUPIED, UNKNOWN
from clue.types import ROBOT_RADIUS, Frame

RES = 0.1
D = 4  # feature axes: 0 wall, 1 asphalt, 2 grass, 3 a thing


class _Axes(Encoder):
    name = "axes"
    dim = D

    def encode_text(self, texts: Sequence[str]) -> np.ndarray:
        return np.eye(D, dtype=np.float32)[[hash(t) % D for t in texts]]

    def encode_frame(self, frame: Frame) -> FeatureImage:
        raise NotImplementedError


def _axis(i: int) -> np.ndarray:
    v = np.zeros(D, np.float32)
    v[i] = 1.0
    return v


def _lmap(free: np.ndarray, walls: np.ndarray, floor: np.ndarray | None = None,
          things: np.ndarray | None = None, void: np.ndarray | None = None,
          max_depth: float = 6.0, low: np.ndarray | None = None) -> LanguageMap:
    """A map whose grid (``RES`` cells, origin 0, 0) is ``free`` seen floor and
    ``walls`` (2.5 m tall voxels and occupied cells); ``floor`` (per cell, a feature
    axis or -1) gives floor voxels their look; ``things`` are 0.5 m tall obstacles the
    floor was seen under (an open frame), ``void`` cells looked at with no floor,
    ``low`` occupied cells of furniture below structure height (a table, 0.7 m)."""
    lmap = LanguageMap(_Axes(), MapConfig(max_depth=max_depth))
    coords, feats = [], []
    wy, wx = np.nonzero(walls)
    for z in range(0, 25, 3):  # up to 2.4 m: structure
        coords.append(np.c_[wx, wy, np.full(len(wx), z)])
        feats.append(np.repeat(_axis(0)[None], len(wx), 0))
    if floor is not None:
        fy, fx = np.nonzero(floor >= 0)
        coords.append(np.c_[fx, fy, np.zeros(len(fx), int)])
        feats.append(np.eye(D, dtype=np.float32)[floor[fy, fx]])
    if things is not None:
        ty, tx = np.nonzero(things)
        for z in (3, 5):
            coords.append(np.c_[tx, ty, np.full(len(tx), z)])
            feats.append(np.repeat(_axis(3)[None], len(tx), 0))
    if low is not None:
        ly, lx = np.nonzero(low)
        for z in (3, 5, 7):
            coords.append(np.c_[lx, ly, np.full(len(lx), z)])
            feats.append(np.repeat(_axis(3)[None], len(lx), 0))
    c = np.vstack(coords).astype(np.int32)
    f = np.vstack(feats).astype(np.float16)
    lmap.voxels = VoxelMap.from_arrays(D, RES, c, f, np.full(len(c), 50.0, np.float32))
    solid = walls if low is None else walls | low
    fv = np.where(free & ~solid, 1.0, 0.0).astype(np.float32)
    ov = np.where(solid, 5.0, 0.0).astype(np.float32)
    n = lmap.occupancy.n_slices
    fs = np.repeat(fv[None], n, 0)
    os_ = np.repeat(ov[None], n, 0)
    vv = None if void is None else void.astype(np.float32)
    lmap.occupancy.load_arrays(np.zeros(2), fv, ov, fs, os_, vv)
    return lmap


def _two_rooms(door_w: float = 0.9) -> tuple[np.ndarray, np.ndarray]:
    """Two 5 x 4 m rooms side by side, a wall between them with a door ``door_w`` wide."""
    h, w = 42, 102
    walls = np.zeros((h, w), bool)
    walls[0, :] = walls[-1, :] = walls[:, 0] = walls[:, -1] = True
    walls[:, 51] = True
    gap = round(door_w / RES)
    walls[21 - gap // 2:21 - gap // 2 + gap, 51] = False
    free = ~walls
    return free, walls


def test_two_rooms_are_two_places_with_a_door_between() -> None:
    free, walls = _two_rooms(0.9)
    pm = segment_places(_lmap(free, walls))
    assert len(pm.places) == 2, pm.places
    west, east = sorted(pm.places.values(), key=lambda p: p.center[0])
    assert west.center[0] < 5.1 < east.center[0]
    for p in (west, east):
        assert p.area_m2 == pytest.approx(20.0, rel=0.1)
    doors = [d for d in pm.doors if d.door]
    assert len(doors) == 1
    (d,) = doors
    assert {d.a, d.b} == {west.id, east.id}
    assert d.xy == pytest.approx((5.15, 2.1), abs=0.3)
    assert d.width_m == pytest.approx(0.9, abs=0.25)
    assert pm.place_at((2.0, 2.0)) == west.id and pm.place_at((8.0, 2.0)) == east.id


def test_without_the_wall_it_is_one_place() -> None:
    _free, walls = _two_rooms(0.9)
    walls[1:-1, 51] = False  # the wall between is gone: one 10 x 4 m room
    pm = segment_places(_lmap(~walls, walls), PlaceConfig(split_m2=1e9))
    assert len(pm.places) == 1 and not pm.doors


def test_open_ground_is_cut_where_its_floor_changes_and_into_bounded_tiles() -> None:
    h, w = 200, 300  # 30 x 20 m of open ground, asphalt west of x = 12 m, grass east
    free = np.ones((h, w), bool)
    walls = np.zeros((h, w), bool)
    floor = np.where(np.arange(w)[None, :] < 120, 1, 2).repeat(h, 0)
    pm = segment_places(_lmap(free, walls, floor=floor), PlaceConfig(max_m2=1e9))
    assert len(pm.places) == 2, [p.bbox for p in pm.places.values()]
    a, b = sorted(pm.places.values(), key=lambda p: p.center[0])
    assert a.bbox[2] == pytest.approx(12.0, abs=1.1) and b.bbox[0] == pytest.approx(12.0, abs=1.1)
    # one look, larger than max_m2: tiles of tile_m fixed in the map frame
    same = np.ones((h, w), int)
    pm = segment_places(_lmap(free, walls, floor=same), PlaceConfig(max_m2=150, tile_m=10))
    assert len(pm.places) == 6
    assert max(p.area_m2 for p in pm.places.values()) <= 150
    # bigger than the floor-look threshold but no change in look: one place
    pm = segment_places(_lmap(free, walls, floor=same), PlaceConfig(max_m2=1e9))
    assert len(pm.places) == 1


def test_a_gradual_border_between_two_floors_does_not_join_them() -> None:
    # 30 x 20 m of open ground: asphalt west of x = 12 m, grass east of x = 15 m, and
    # between them a border whose 1 m cells hold a quarter, a half and three quarters of
    # grass voxels (as where a lawn meets a car park, seen from afar). Linking cell to
    # cell, each step alike, runs from one floor to the other; the regions' means do
    # not, and the seam between is no place of its own.
    h, w = 200, 300
    free = np.ones((h, w), bool)
    walls = np.zeros((h, w), bool)
    x = np.arange(w)
    share = np.clip((x // 10 - 11) / 4.0, 0.0, 1.0)  # grass share per 1 m column
    rng = np.random.default_rng(0)
    floor = np.where(rng.random((h, w)) < share[None, :], 2, 1)
    pm = segment_places(_lmap(free, walls, floor=floor))
    assert len(pm.places) == 2, [p.bbox for p in pm.places.values()]
    a, b = sorted(pm.places.values(), key=lambda p: p.center[0])
    assert 12.0 <= a.bbox[2] <= 15.0 and 12.0 <= b.bbox[0] <= 15.0, (a.bbox, b.bbox)


def test_one_floor_seen_in_stretches_is_one_place() -> None:
    # a 40 m track of one look whose floor the map holds in stretches: 1.5 m strips
    # between them were driven past but no floor voxel landed there
    h, w = 60, 400
    free = np.ones((h, w), bool)
    walls = np.zeros((h, w), bool)
    floor = np.ones((h, w), int)
    for x0 in (120, 260):
        floor[:, x0:x0 + 15] = -1
    pm = segment_places(_lmap(free, walls, floor=floor))
    assert len(pm.places) == 1, [p.bbox for p in pm.places.values()]
    # the same stretches 6 m apart are two pieces of ground, two places
    floor[:, 120:180] = -1
    floor[:, 260:275] = 1
    pm = segment_places(_lmap(free, walls, floor=floor))
    assert len(pm.places) == 2, [p.bbox for p in pm.places.values()]


def test_a_thing_on_unseen_ground_lies_in_the_open_ground_beside_it() -> None:
    # a 20 m x 20 m seen field of grass with unseen ground past its east edge: a thing
    # 4 m past the edge (seen from afar before any of its floor) lies in the field; so
    # does seen space whose floor no voxel reached (under a trailer); a point past a
    # room's wall, behind a door, lies in no place
    h, w = 200, 300
    free = np.zeros((h, w), bool)
    free[:, :200] = True  # east of x = 20 m: never seen
    walls = np.zeros((h, w), bool)
    floor = np.where(free, 2, -1)
    floor[80:120, 80:120] = -1  # seen free, no floor voxel
    pm = segment_places(_lmap(free, walls, floor=floor), PlaceConfig(split_m2=50.0))
    (field,) = pm.places.values()
    assert field.open_ground
    assert pm.place_at((10.0, 10.0)) == field.id  # no floor voxel, but seen space
    assert pm.place_at((24.0, 10.0)) == field.id  # 4 m out on unseen ground
    assert pm.place_at((30.0, 10.0)) == 0  # 10 m out: too far to say
    rooms_free, rooms_walls = (np.pad(a, ((0, 0), (0, 40))) for a in _two_rooms(0.9))
    rooms = segment_places(_lmap(rooms_free, rooms_walls))  # unseen east of the rooms
    assert not any(p.open_ground for p in rooms.places.values())
    assert rooms.grid.data[rooms.grid.to_cell((12.0, 2.0))] == UNKNOWN
    assert rooms.place_at((12.0, 2.0)) == 0  # 2 m past the east wall


def test_a_place_s_centre_is_where_the_robot_can_stand() -> None:
    # a 5 x 4 m room with a 3 x 2 m table in its middle: the table is space of the
    # room (furniture does not cut it), but a drive to the room must not end on it
    free, walls = _two_rooms(0.9)
    walls[1:-1, 51] = True  # one closed room west, and one east
    table = np.zeros_like(free)
    table[11:31, 10:40] = True
    pm = segment_places(_lmap(free, walls, low=table))
    west = min(pm.places.values(), key=lambda p: p.center[0])
    cy, cx = pm.grid.to_cell(west.center)
    assert pm.grid.data[cy, cx] == FREE
    assert pm.place_at((2.5, 2.1)) == west.id  # the table top is in the room
    ty, tx = np.nonzero(table)
    gap = np.min(np.hypot(ty - cy, tx - cx)) * RES
    assert gap >= ROBOT_RADIUS + 0.1, (west.center, gap)


def _open_field(size_m: float = 30.0) -> tuple[np.ndarray, np.ndarray]:
    """A seen disc of ``size_m`` across amid the unseen (outdoors, from the robot)."""
    n = int(size_m / RES) + 40
    yy, xx = np.mgrid[:n, :n]
    c = n / 2
    free = (yy - c) ** 2 + (xx - c) ** 2 <= (size_m / 2 / RES) ** 2
    return free, np.zeros((n, n), bool)


def test_a_long_boundary_is_many_goals_a_bounded_distance_apart() -> None:
    free, walls = _open_field(30.0)
    lmap = _lmap(free, walls, max_depth=15.0)  # spacing: 5 m of boundary a piece
    c = free.shape[0] * RES / 2
    robot = np.array([c, c])
    pieces = frontier_pieces(lmap, robot, ROBOT_RADIUS)
    # a circle of ~94 m: about 19 pieces of 5 m, every compass sector open has goals
    assert len(pieces) >= 12, len(pieces)
    assert max(p.span_m for p in pieces) <= 7.0
    sectors = {compass(p.middle[0] - c, p.middle[1] - c) for p in pieces}
    assert len(sectors) == 8, sectors
    grid = lmap.grid()
    blocked = grid.inflated(ROBOT_RADIUS, unknown_blocks=True)
    for p in pieces:
        # each goal: in seen free space, reachable by the robot's own planner
        cell = grid.to_cell(p.goal)
        assert grid.data[cell] == FREE
        assert astar(blocked, grid.to_cell(tuple(robot)), cell) is not None, p.goal


def test_no_goal_inside_an_obstacles_outline_and_none_past_the_worlds_edge() -> None:
    free, walls = _open_field(20.0)
    n = free.shape[0]
    c = n * RES / 2
    things = np.zeros_like(free)
    # a trailer's open frame over the floor on the east: the floor under it was seen
    things[int(c / RES) - 15:int(c / RES) + 15, n - 40:n - 20] = True
    pieces = frontier_pieces(_lmap(free, walls, things=things, max_depth=15.0),
                             np.array([c, c]), ROBOT_RADIUS)
    _ty, _tx = np.nonzero(things)
    for p in pieces:
        gx, gy = int(p.goal[0] / RES), int(p.goal[1] / RES)
        assert not things[max(gy - 3, 0):gy + 4, max(gx - 3, 0):gx + 4].any(), p.goal
    # the west half of the boundary: looked at, no floor there (a drop, the world's end)
    void = np.zeros_like(free)
    void[:, : n // 2] = ~free[:, : n // 2]
    pieces = frontier_pieces(_lmap(free, walls, void=void, max_depth=15.0),
                             np.array([c, c]), ROBOT_RADIUS)
    assert pieces and all(p.middle[0] > c - 2.0 for p in pieces), [p.middle for p in pieces]


def test_path_distance_goes_round_the_wall() -> None:
    free, walls = _two_rooms(0.9)
    walls[21 - 4:21 + 5, 51] = True  # no door: the wall is closed ...
    walls[1:6, 51] = False  # ... but at its south end
    lmap = _lmap(free & ~walls, walls)
    grid = lmap.grid()
    blocked = grid.inflated(ROBOT_RADIUS, unknown_blocks=True)
    field = field_from(grid, blocked, (4.0, 2.1))
    straight = 2.0
    d = distance_at(field, grid, (6.0, 2.1))
    assert d is not None and d > straight + 2.5, d  # down to the gap at y < 0.6 and back
    assert distance_at(field, grid, (4.0, 3.1)) == pytest.approx(1.0, abs=0.15)


def test_unknown_and_occupied_cells_are_not_free() -> None:
    free, walls = _two_rooms()
    grid = _lmap(free, walls).grid()
    assert grid.data[0, 0] == OCCUPIED and grid.data[10, 10] == FREE
    assert (grid.data == UNKNOWN).sum() == 0


def test_no_goal_where_only_the_floor_under_something_was_seen() -> None:
    """A truck's cab over the floor: the camera saw the floor under it, never the air at
    the body's height, and the cab's own face was not mapped. No goal stands there."""
    free, walls = _open_field(20.0)
    n = free.shape[0]
    c = n * RES / 2
    lmap = _lmap(free, walls, max_depth=15.0)
    occ = lmap.occupancy
    under = np.zeros_like(free)
    under[:, n - 45:] = True  # the east strip: seen only low down
    fs = occ.slice_free_votes.copy()
    fs[4:, under] = 0.0  # no free ray at 0.5 m and above there
    occ.load_arrays(np.zeros(2), occ.free_votes, occ.occ_votes, fs, occ.slice_occ_votes,
                    occ.void_votes)
    pieces = frontier_pieces(lmap, np.array([c, c]), ROBOT_RADIUS)
    assert pieces
    assert all(p.goal[0] < (n - 45) * RES for p in pieces), [p.goal for p in pieces]


def test_a_goal_keeps_room_from_a_thing_seen_only_in_part() -> None:
    """The near face of a table top seen from afar is all the map shows of it: a goal at
    the bare clearance from that face stands inside the rest. Where a cell with more
    room sees the piece, the goal is there; down a corridor too narrow for the room, the
    goal is still at the bare clearance (none is lost)."""
    free, walls = _open_field(20.0)
    n = free.shape[0]
    c = n * RES / 2
    robot = np.array([c, c])
    east = max(frontier_pieces(_lmap(free, walls, max_depth=15.0), robot, ROBOT_RADIUS),
               key=lambda p: p.middle[0])
    gx, gy = int(east.goal[0] / RES), int(east.goal[1] / RES)
    things = np.zeros_like(free)
    things[gy - 10:gy + 11, gx - 5] = True  # a face 2 m long, 0.5 m short of that goal
    pieces = frontier_pieces(_lmap(free, walls, things=things, max_depth=15.0), robot,
                             ROBOT_RADIUS)
    ty, tx = np.nonzero(things)
    face = np.c_[(tx + 0.5) * RES, (ty + 0.5) * RES]
    near = min(pieces, key=lambda p: math.dist(p.middle, east.middle))
    assert math.dist(near.middle, east.middle) < 1.0
    room = float(np.min(np.linalg.norm(face - np.asarray(near.goal), axis=1)))
    assert room >= ROBOT_RADIUS + 0.1 + 0.35, (room, near.goal)
    # a corridor 1.4 m wide from a room to the unseen: 0.7 m from each wall at most
    h, w = 60, 120
    walls = np.zeros((h, w), bool)
    walls[0, :41] = walls[-1, :41] = walls[:, 0] = walls[:, 40] = True
    walls[23, 40:] = walls[37, 40:] = True
    walls[24:37, 40] = False
    free = np.zeros((h, w), bool)
    free[1:-1, 1:40] = True
    free[24:37, 40:90] = True  # seen 5 m down the corridor, the rest unseen
    pieces = frontier_pieces(_lmap(free, walls, max_depth=15.0), np.array([2.0, 3.0]),
                             ROBOT_RADIUS)
    assert any(p.middle[0] > 8.5 for p in pieces), [p.middle for p in pieces]


def test_a_thing_standing_where_no_floor_was_placed_takes_the_place_round_its_outline() -> None:
    """A tree's canopy hides the ground round its trunk: no floor is placed within the
    usual reach of its middle, but its node is shown in the place round its outline."""
    from clue.episode.events import MapGrew
    from clue.episode.state import EpisodeState

    free, walls = _two_rooms()
    canopy = np.zeros_like(walls)
    canopy[9:33, 13:37] = True  # 2.4 m across, in the west room
    lmap = _lmap(free & ~canopy, walls | canopy)
    state = EpisodeState(lmap)
    state.apply(MapGrew((1.0, 1.0)))
    west = state.place_of((1.0, 1.0))
    assert west
    assert state.place_of((2.5, 2.1)) == ""  # 1.2 m from the floor
    assert state.place_of((2.5, 2.1), size=2.4) == west


def test_nested_areas_hold_a_point_in_the_smallest() -> None:
    from types import SimpleNamespace

    from clue.bench.places import _area_of

    yard = SimpleNamespace(rect=(0.0, 0.0, 14.0, 6.0))
    shed = SimpleNamespace(rect=(10.0, 2.0, 13.0, 5.0))
    pts = np.array([[11.0, 3.0], [2.0, 3.0], [20.0, 3.0]])
    for areas, want in (([yard, shed], [1, 0, -1]), ([shed, yard], [0, 1, -1])):
        got = _area_of(SimpleNamespace(areas=areas), pts)  # type: ignore[arg-type]
        assert got.tolist() == want
    # ... and the one listed later is drawn over the other, whatever its index
    from clue.world.render import _area_heights

    strip = [SimpleNamespace(rect=(float(i), 20.0, i + 1.0, 21.0)) for i in range(3)]
    z = _area_heights(SimpleNamespace(areas=[*strip, yard, shed]))  # type: ignore[arg-type]
    assert z[4] > z[3] and len(set(z[:3])) == 3


def test_a_speck_of_floor_seen_far_off_is_no_place() -> None:
    """A square metre of floor seen past the unknown borders no place: it is none of its
    own (the room is one place, the speck none)."""
    h, w = 42, 202
    walls = np.zeros((h, w), bool)
    walls[0, :52] = walls[-1, :52] = walls[:, 0] = walls[:, 51] = True
    free = np.zeros((h, w), bool)
    free[1:-1, 1:51] = True
    free[15:25, 150:160] = True  # 1 x 1 m, 10 m beyond the room's east wall
    pm = segment_places(_lmap(free, walls))
    assert len(pm.places) == 1, pm.places
    assert pm.place_at((15.5, 2.0), reach=0.0) == 0
