"""Grounding that yields objects: one candidate per object, a focus on it, weak matches
shown, no twin after a re-query, viewpoints that see their object (never through a
wall), and objects the VLM reports placed by back-projection. Synthetic maps with known
geometry, so each property is checked against numbers, not against a scene."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from clue.episode.events import DriveFailed, Found, Held, Inspected, MapGrew, Placed
from clue.episode.state import EpisodeState
from clue.graph import Graph
from clue.grounding import GroundingConfig, GroundingResult, ground
from clue.mapping.encoders.base import Encoder, FeatureImage
from clue.mapping.language_map import LanguageMap
from clue.mapping.voxel_map import VoxelMap
from clue.policy.observation import SeenView
from clue.types import ROBOT_RADIUS, Frame, Intrinsics
from clue.vlm.base import Inspection, SeenObject
from clue.vlm.marker import back_project

DATA = Path(__file__).parent / "data"

D = 12
WORDS = {"bag": 0, "object": 1, "ground": 2, "wall": 3, "floor": 4, "duffel bag": 5,
         "backpack": 6, "box": 7, "chair": 8, "shelf": 9, "jacket": 10, "bin": 11}


class WordEncoder(Encoder):
    """Each known word is its own axis: similarities are exact numbers."""

    name = "words"
    dim = D

    def encode_text(self, texts: Sequence[str]) -> np.ndarray:
        out = np.zeros((len(texts), D), np.float32)
        for i, t in enumerate(texts):
            out[i, WORDS[t]] = 1.0
        return out

    def encode_frame(self, frame: Frame) -> FeatureImage:
        raise NotImplementedError


def _grounded(state: EpisodeState, g: GroundingResult, step: int) -> tuple[list[str], list[str]]:
    """What a query's grounding made nodes of: (candidates, weak matches)."""
    got = state.apply(Found(g, step))
    return list(got.nodes), list(got.weak)


def _inspected(state: EpisodeState, obj: str, frame: Frame, reply: Inspection,
               step: int) -> list[SeenView]:
    return list(state.apply(Inspected(obj, frame, reply, step)).seen)


def _blob(lo: tuple[int, int, int], size: tuple[int, int, int]) -> np.ndarray:
    g = np.stack(np.meshgrid(*[np.arange(s) for s in size], indexing="ij"), -1).reshape(-1, 3)
    return g + np.asarray(lo)


def _map(parts: Sequence[tuple[np.ndarray, np.ndarray] | tuple[np.ndarray, np.ndarray, float]],
         free: tuple[int, int] = (100, 100),
         walls: Sequence[tuple[slice, slice]] = ()) -> LanguageMap:
    """A map from (voxel coords, feature[, hits]) parts (50 hits unless given), with a
    free 10 m x 10 m grid (minus ``walls`` cells, marked occupied)."""
    lmap = LanguageMap(WordEncoder())
    coords = np.vstack([p[0] for p in parts]).astype(np.int32)
    feats = np.vstack([np.repeat(p[1][None].astype(np.float16), len(p[0]), 0) for p in parts])
    hits = np.concatenate([np.full(len(p[0]), p[2] if len(p) > 2 else 50.0, np.float32)
                           for p in parts])
    lmap.voxels = VoxelMap.from_arrays(D, 0.1, coords, feats, hits)
    fv = np.ones(free, np.float32)
    ov = np.zeros(free, np.float32)
    for w in walls:
        ov[w] = 5.0
    lmap.occupancy.load_arrays(np.zeros(2), fv, ov)
    return lmap


def _unit(*weights: tuple[str, float]) -> np.ndarray:
    v = np.zeros(D, np.float32)
    for w, a in weights:
        v[WORDS[w]] = a
    return v / np.linalg.norm(v)


def test_two_adjacent_objects_split_into_two_candidates() -> None:
    bag = _unit(("bag", 1.0))
    # Two bags 0.2 m apart (one empty voxel between), and a backpack touching a duffel
    # bag: both match "bag", but their features say they are two things.
    backpack, duffel = _unit(("bag", 1.0), ("backpack", 1.0)), _unit(("bag", 1.0),
                                                                     ("duffel bag", 1.0))
    lmap = _map([(_blob((10, 10, 0), (4, 4, 4)), bag), (_blob((15, 10, 0), (4, 4, 4)), bag),
                 (_blob((40, 40, 0), (4, 4, 4)), backpack), (_blob((44, 40, 0), (4, 4, 4)),
                                                             duffel)])
    r = ground(lmap, "bag", (5.0, 5.0))
    xs = sorted(round(c.focus_xyz[0], 1) for c in r.candidates)
    assert len(r.candidates) == 4, xs
    for c in r.candidates:
        assert c.size == 64
        assert c.extent == pytest.approx((0.4, 0.4, 0.4), abs=0.05)
    # the focus lies on a voxel of its own object
    assert xs[:2] == [pytest.approx(1.2, abs=0.2), pytest.approx(1.7, abs=0.2)]


def test_parts_of_one_object_that_the_map_cut_apart_are_one_candidate() -> None:
    chair, shelf, bin_ = _unit(("chair", 1.0)), _unit(("shelf", 1.0)), _unit(("bin", 1.0))
    # A chair whose column was never resolved: a base on the floor, a seat 0.3 m above it,
    # nothing in the map between them.
    stacked = _map([(_blob((10, 10, 0), (5, 5, 1)), chair), (_blob((11, 11, 4), (3, 3, 1)), chair)])
    (c,) = ground(stacked, "chair", (5.0, 5.0)).candidates
    assert c.extent[2] == pytest.approx(0.5, abs=0.06)  # base to seat
    # A thin back seen by few pixels where it meets the seat: DBSCAN cuts it off there
    # (the junction voxels are no core); touching the seat, it is the seat's chair.
    thin = _map([(_blob((60, 60, 4), (4, 4, 1)), chair),
                 (_blob((60, 64, 4), (4, 1, 1)), chair, 1.0),  # the junction: 1 hit
                 (_blob((60, 65, 3), (4, 1, 5)), chair)])
    assert len(ground(thin, "chair", (5.0, 5.0)).candidates) == 1
    # Two bins one above the other on a shelf: the board between them holds the upper
    # one up, so they stay two.
    shelved = _map([(_blob((40, 40, 0), (3, 3, 3)), bin_), (_blob((38, 38, 4), (7, 7, 1)), shelf),
                    (_blob((40, 40, 5), (3, 3, 3)), bin_)])
    assert len(ground(shelved, "bin", (5.0, 5.0)).candidates) == 2
    # Two broad boxes side by side, one voxel apart, stay two (as before).
    box = _unit(("box", 1.0))
    apart = _map([(_blob((10, 10, 0), (4, 4, 4)), box), (_blob((15, 10, 0), (4, 4, 4)), box)])
    assert len(ground(apart, "box", (5.0, 5.0)).candidates) == 2


def test_a_surface_seen_thinly_from_afar_is_one_candidate_not_dozens_of_specks() -> None:
    """A strip of river bank 20 m off: every other column of voxels seen, most by two
    pixels, a few patches well (DBSCAN's cores: each alone a speck of a candidate). The
    noise between, gathered across gaps of a voxel, joins them: one candidate. Two
    thinly seen strips of two kinds side by side stay two (a part of noise is split by
    features too); noise that touches no core stays noise; two well-seen boxes a
    voxel apart stay two."""
    from dataclasses import replace

    bag = _unit(("bag", 1.0))
    strip = np.array([(x, y, 0) for x in range(10, 70, 2) for y in range(20, 28)
                      if not (x % 10 == 0 and y < 22)])
    patches = np.array([(x + dx, y, 0) for x in range(10, 70, 10) for dx in (0, 1)
                        for y in (20, 21)])
    bare = np.array([(x, y, 0) for x in range(10, 40, 2) for y in range(60, 63)])
    lmap = _map([(strip, bag, 2.0), (patches, bag, 50.0), (bare, bag, 2.0)])
    r = ground(lmap, "bag", (5.0, 5.0))
    assert len(r.candidates) == 1, [c.extent for c in r.candidates]
    assert r.candidates[0].extent[0] == pytest.approx(6.0, abs=0.3)
    # noise alone, with no core to join: nothing (and no error)
    assert ground(_map([(bare, bag, 2.0)]), "bag", (5.0, 5.0)).candidates == []
    # the rule is what makes it one: without it each patch is a candidate of its own
    off = GroundingConfig(query=replace(lmap.query_config(), sparse_eps=None))
    assert len(ground(lmap, "bag", (5.0, 5.0), off).candidates) == 6
    backpack, duffel = _unit(("bag", 1.0), ("backpack", 1.0)), _unit(("bag", 1.0),
                                                                     ("duffel bag", 1.0))
    two = ground(_map([(part[side(part)], kind, hits)
                       for part, hits in ((strip, 2.0), (patches, 50.0))
                       for side, kind in ((lambda a: a[:, 0] < 40, backpack),
                                          (lambda a: a[:, 0] >= 40, duffel))]),
                 "bag", (5.0, 5.0))
    assert len(two.candidates) == 2
    box = _unit(("box", 1.0))
    apart = _map([(_blob((10, 10, 0), (4, 4, 4)), box), (_blob((15, 10, 0), (4, 4, 4)), box),
                  (strip, box, 2.0), (patches, box, 50.0)])
    assert len(ground(apart, "box", (5.0, 5.0)).candidates) == 3


def test_the_sides_of_one_thing_with_nothing_ever_seen_between_them_are_one_candidate() -> None:
    """A vehicle seen from its two sides: two alike faces 0.6 m apart, its body between
    them where no ray passed. With the space between them never seen clear at their
    height they are one candidate; seen clear there (two cars a hand apart, the ground
    between them in view), two; seen clear only below them (under a truck's body), one."""
    box = _unit(("box", 1.0))
    west = _blob((20, 20, 2), (1, 20, 10))  # x = 2.0 m, 0.2-1.2 m high
    east = _blob((27, 20, 2), (1, 20, 10))  # x = 2.7 m

    def with_slices(seen_between: slice) -> LanguageMap:
        lmap = _map([(west, box), (east, box)])
        occ = lmap.occupancy
        n, shape = occ.n_slices, occ.free_votes.shape
        free, hit = np.ones((n, *shape), np.float32), np.zeros((n, *shape), np.float32)
        free[:, 20:40, 20:28] = 0.0  # the body: no ray crossed it...
        free[seen_between, 20:40, 21:27] = 1.0  # ...except in these slices
        hit[:, 20:40, 20] = hit[:, 20:40, 27] = 5.0
        occ.load_arrays(np.zeros(2), occ.free_votes, occ.occ_votes, free, hit)
        return lmap

    assert len(ground(with_slices(slice(0, 0)), "box", (5.0, 5.0)).candidates) == 1
    assert len(ground(with_slices(slice(0, None)), "box", (5.0, 5.0)).candidates) == 2
    assert len(ground(with_slices(slice(0, 1)), "box", (5.0, 5.0)).candidates) == 1
    # Two bodies seen whole (crates a hand apart along a wall) with the gap between
    # them in shadow at the back but seen clear between their middles: two. Two faces
    # with the same gap are the sides of one body: one.
    def gap_seen_between_middles(a: np.ndarray, b: np.ndarray) -> LanguageMap:
        lmap = _map([(a, box), (b, box)])
        occ = lmap.occupancy
        n, shape = occ.n_slices, occ.free_votes.shape
        free, hit = np.ones((n, *shape), np.float32), np.zeros((n, *shape), np.float32)
        free[:, 20:40, 16:28] = 0.0
        free[:, 28:32, 20:24] = 1.0
        occ.load_arrays(np.zeros(2), occ.free_votes, occ.occ_votes, free, hit)
        return lmap

    bodies = (_blob((16, 20, 2), (4, 20, 10)), _blob((24, 20, 2), (4, 20, 10)))
    faces = (_blob((19, 20, 2), (1, 20, 10)), _blob((24, 20, 2), (1, 20, 10)))
    assert len(ground(gap_seen_between_middles(*bodies), "box", (5.0, 5.0)).candidates) == 2
    assert len(ground(gap_seen_between_middles(*faces), "box", (5.0, 5.0)).candidates) == 1
    # a map without the slices' votes cannot tell: the faces stay two
    assert len(ground(_map([(west, box), (east, box)]), "box", (5.0, 5.0)).candidates) == 2
    # nor can one of things above the robot's height, where no slice records a ray
    # (two helmets on a high rack)
    lifted = with_slices(slice(0, 0))
    up = np.array([0, 0, 13])
    lifted.voxels = _map([(west + up, box), (east + up, box)]).voxels
    assert len(ground(lifted, "box", (5.0, 5.0)).candidates) == 2


def test_the_floor_under_an_object_where_their_features_mixed_is_part_of_it() -> None:
    """A bin's body from 0.1 m up, and the floor's layer of voxels under its footprint
    where the bin's features mixed with the floor's: a feature split cuts that layer off,
    but it is the bin's base, not a second bin. A bin-like patch of floor far from any
    bin stays a candidate of its own."""
    bin_, base = _unit(("bin", 1.0)), _unit(("bin", 1.0), ("floor", 0.6))
    body = _blob((30, 30, 1), (5, 5, 8))
    under = np.array([(x, y, 0) for x in range(29, 36) for y in range(29, 36)
                      if x in (29, 35) or y in (29, 35) or (x + y) % 3 == 0])
    lmap = _map([(body, bin_), (under, base)])
    (c,) = ground(lmap, "bin", (1.0, 1.0)).candidates
    assert c.base_z == pytest.approx(0.0, abs=0.01)
    apart = _map([(body, bin_), (_blob((60, 60, 0), (4, 4, 1)), base)])
    assert len(ground(apart, "bin", (1.0, 1.0)).candidates) == 2


def test_the_queried_thing_lying_flat_on_a_look_alike_is_a_candidate_of_its_own() -> None:
    """A flat box lying on a shelf board fills voxels of the board's own layer. The board
    is somewhat box-like, so "box" retains it too: the feature split cuts the two apart,
    and the box, far more box-like than the board, is not a patch of it to be absorbed
    (a cutting board on a prep table). A patch where a jacket's features mixed into a
    chair's seat is less chair-like than the seat, and stays part of it."""
    box, board = _unit(("box", 1.0)), _unit(("shelf", 1.0), ("box", 0.25))
    flat = _blob((23, 22, 3), (4, 3, 1))
    top = np.array([p for p in _blob((20, 20, 3), (10, 7, 1))
                    if not any((p == q).all() for q in flat)])
    legs = np.vstack([_blob((x, y, 0), (1, 1, 3)) for x in (20, 29) for y in (20, 26)])
    lmap = _map([(top, board), (legs, board), (flat, box)])
    r = ground(lmap, "box", (1.0, 1.0))
    assert len(r.candidates) == 1, [(c.size, c.confidence) for c in r.candidates]
    (c,) = r.candidates
    assert c.size == len(flat) and c.extent[:2] == pytest.approx((0.4, 0.3), abs=0.05)
    assert r.query is not None and len(r.query.clusters) >= 2  # the board is a cluster apart
    chair, mixed = _unit(("chair", 1.0)), _unit(("chair", 1.0), ("jacket", 1.0))
    seat = _blob((50, 50, 3), (8, 8, 1))
    patch = _blob((52, 52, 3), (3, 3, 1))
    rest = np.array([p for p in seat if not any((p == q).all() for q in patch)])
    (one,) = ground(_map([(rest, chair), (patch, mixed)]), "chair", (1.0, 1.0)).candidates
    assert one.size == len(seat)


def test_something_else_lying_on_the_object_blocks_the_view_from_its_side() -> None:
    chair, jacket = _unit(("chair", 1.0)), _unit(("jacket", 1.0))
    # A chair seat, with a jacket lying over its east half; the robot is to the east.
    seat = _blob((50, 50, 3), (6, 6, 1))
    lmap = _map([(seat, chair), (_blob((53, 50, 4), (3, 6, 2)), jacket)])
    (c,) = ground(lmap, "chair", (8.0, 5.3)).candidates
    assert c.viewpoint_xy is not None and not c.approach
    fx = c.focus_xyz[0]
    assert fx < 5.3, c.focus_xyz  # the focus is on the seat's open half ...
    assert c.viewpoint_xy[0] < fx + 0.3, (c.viewpoint_xy, c.focus_xyz)  # ... not seen past it
    # Without the jacket the robot's own side is best.
    (c2,) = ground(_map([(seat, chair)]), "chair", (8.0, 5.3)).candidates
    assert c2.viewpoint_xy is not None and c2.viewpoint_xy[0] > 6.0


def test_what_the_robot_took_away_blocks_no_view() -> None:
    """The jacket over the chair's east half was picked up: the map still holds its
    voxels, but they no longer hide the seat, so the robot's own side is fine again."""
    chair, jacket = _unit(("chair", 1.0)), _unit(("jacket", 1.0))
    seat = _blob((50, 50, 3), (6, 6, 1))
    lmap = _map([(seat, chair), (_blob((53, 50, 4), (3, 6, 2)), jacket)])
    coats = ground(lmap, "jacket", (8.0, 5.3)).query
    assert coats is not None and coats.clusters
    rows = coats.clusters[0].rows
    (c,) = ground(lmap, "chair", (8.0, 5.3), moved=rows).candidates
    assert c.viewpoint_xy is not None and c.viewpoint_xy[0] > 6.0


def test_focus_is_not_pulled_off_the_object_by_bleeding() -> None:
    bag = _unit(("bag", 1.0))
    bleed = _unit(("bag", 1.0), ("wall", 0.75))  # a wall behind it, retained less surely
    lmap = _map([(_blob((10, 10, 5), (3, 3, 3)), bag), (_blob((13, 8, 0), (1, 8, 12)), bleed)])
    c = ground(lmap, "bag", (0.0, 1.1)).candidates[0]  # the most confident one
    assert 1.0 <= c.focus_xyz[0] <= 1.3 and 0.5 <= c.focus_xyz[2] <= 0.8
    assert c.base_z == pytest.approx(0.5, abs=0.06)  # it sits on something 0.5 m up


def test_weak_matches_are_reported_when_nothing_passes_lambda() -> None:
    weak = _unit(("bag", 1.0), ("object", 0.9))  # kappa about 0.68: retained, below 0.75
    lmap = _map([(_blob((20, 20, 0), (4, 4, 4)), weak)])
    r = ground(lmap, "bag", (1.0, 1.0))
    assert r.candidates == [] and r.broadened_hint is not None
    (w,) = r.weak
    assert w.weak and 0.6 <= w.confidence <= 0.75
    assert w.viewpoint_xy is not None


def test_a_look_alike_far_below_the_best_match_is_weak() -> None:
    """Office chairs at 0.76 for "desk" beside desks at 0.92: the chairs are look-alikes,
    listed as weak, not candidates to drive to; without the margin lambda alone decides."""
    bag = _unit(("bag", 1.0))
    alike = _unit(("bag", 1.0), ("object", 0.8))  # kappa about 0.83, the bag 1.0
    lmap = _map([(_blob((20, 20, 0), (4, 4, 4)), bag), (_blob((60, 60, 0), (4, 4, 4)), alike)])
    r = ground(lmap, "bag", (1.0, 1.0))
    (best,) = r.candidates
    (w,) = r.weak
    assert best.confidence - w.confidence > 0.12 and w.confidence > 0.75
    assert w.focus_xy[0] > 5.0 and best.focus_xy[0] < 3.0
    loose = ground(lmap, "bag", (1.0, 1.0), GroundingConfig(relative_margin=None))
    assert len(loose.candidates) == 2 and loose.weak == []


def test_no_twin_after_a_requery_or_another_concept() -> None:
    bag = _unit(("bag", 1.0), ("backpack", 0.8))
    lmap = _map([(_blob((20, 20, 0), (4, 4, 5)), bag), (_blob((50, 20, 0), (4, 4, 5)), bag)])
    b = EpisodeState(lmap)
    graph = b.graph
    first, _ = _grounded(b, ground(lmap, "bag", (1.0, 1.0)), 1)
    again, _ = _grounded(b, ground(lmap, "bag", (3.0, 1.0)), 2)
    other, _ = _grounded(b, ground(lmap, "backpack", (3.0, 1.0)), 3)
    assert len(first) == 2 and sorted(again) == sorted(first) and sorted(other) == sorted(first)
    assert len(graph.objects()) == 2
    assert set(graph[first[0]].concepts) == {"bag", "backpack"}
    assert all(n.startswith("bag_") for n in first)  # names stay as they were


def test_no_viewpoint_behind_a_wall() -> None:
    box = _unit(("box", 1.0))
    wall = _unit(("wall", 1.0))
    # A wall along x = 3.0 m from y = 0 to 8 m (a door above y = 8), 2.5 m tall; the box
    # stands at x = 4 m, y = 1 m, just beyond it; the robot is on the near side.
    wall_vox = _blob((30, 0, 0), (1, 80, 25))
    lmap = _map([(_blob((40, 10, 0), (3, 3, 5)), box), (wall_vox, wall)],
                walls=[(slice(0, 80), slice(30, 31))])
    (c,) = ground(lmap, "box", (1.0, 1.0)).candidates
    assert c.viewpoint_xy is not None
    assert c.viewpoint_xy[0] > 3.3, c.viewpoint_xy  # on the box's side, reached via the door
    # With the door closed there is no way round: no viewpoint rather than a blind one.
    shut = _map([(_blob((40, 10, 0), (3, 3, 5)), box), (_blob((30, 0, 0), (1, 100, 25)), wall)],
                walls=[(slice(0, 100), slice(30, 31))])
    (c2,) = ground(shut, "box", (1.0, 1.0)).candidates
    # ... only the nearest reachable place, marked as such (to go and see more from)
    assert c2.approach and c2.viewpoint_xy is not None and c2.viewpoint_xy[0] < 3.0
    assert "planned once the robot sees more" in c2.viewpoint_why
    # standing there, with still no better place: the reason says so, not "once it sees"
    (c3,) = ground(shut, "box", c2.viewpoint_xy).candidates
    assert c3.approach and "stands there now" in c3.viewpoint_why, c3.viewpoint_why


def test_no_viewpoint_behind_the_wall_a_wide_shelf_stands_against() -> None:
    """A 2 m shelf against a wall (x = 3.0 m), its boards 0.9-1.1 m up, level with the
    camera: the wall behind it lies within the shelf's radius of the focus and in the
    focus's layer of voxels, but it has wall above it, so it is no surface the shelf
    stands on: it blocks the view from the far side."""
    shelf = _unit(("shelf", 1.0))
    wall = _unit(("wall", 1.0))
    wall_vox = _blob((30, 0, 0), (1, 80, 25))
    lmap = _map([(_blob((31, 30, 9), (4, 20, 2)), shelf), (wall_vox, wall)],
                walls=[(slice(0, 80), slice(30, 31))])
    (c,) = ground(lmap, "shelf", (1.0, 4.0)).candidates
    assert c.viewpoint_xy is not None
    assert c.viewpoint_xy[0] > 3.2, c.viewpoint_xy  # on the shelf's side, via the door


def _east_frame(depth: float) -> Frame:
    k = Intrinsics.from_fov(64, 48, 90.0)
    t = np.eye(4)
    t[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    t[:3, 3] = [1.0, 2.0, 1.0]
    return Frame(rgb=np.zeros((48, 64, 3), np.uint8), depth=np.full((48, 64), depth, np.float32),
                 intrinsics=k, cam_to_world=t)


def test_a_reported_object_is_back_projected_to_its_map_coordinates() -> None:
    f = _east_frame(2.0)
    k = f.intrinsics
    # The image centre at 2 m: 2 m ahead of the camera at (1, 2, 1), facing +x.
    assert back_project(f, k.cx, k.cy) == pytest.approx([3.0, 2.0, 1.0], abs=1e-6)
    # 16 px right of centre at fx = 32: 1 m to the camera's right (world -y).
    assert back_project(f, k.cx + 16, k.cy) == pytest.approx([3.0, 1.0, 1.0], abs=1e-6)
    assert back_project(_east_frame(0.0), k.cx, k.cy) is None  # no depth, no point
    lmap = _map([(_blob((80, 80, 0), (2, 2, 2)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    _grounded(b, ground(lmap, "box", (1.0, 1.0)), 1)
    (box,) = graph.objects()
    reply = Inspection("object", SeenObject("box", "a cardboard box", k.cx, k.cy), "a box",
                       [SeenObject("backpack", "a black backpack", k.cx + 16, k.cy,
                                   text="JANSPORT")], "text")
    (seen,) = _inspected(b, box.name, f, reply, 2)
    node = graph[seen.node]
    assert node.role == "seen" and node.label == "backpack"
    assert node.xy == pytest.approx((3.0, 1.0), abs=0.01)
    assert "JANSPORT" in node.evidence[-1].scene_text
    assert graph[box.name].status == "inspected"
    # Reported again from elsewhere, it updates that node rather than adding a twin.
    _inspected(b, box.name, f, reply, 3)
    assert len(graph.objects()) == 2


def test_the_observation_keeps_evidence_through_grasp_and_place() -> None:
    lmap = _map([(_blob((30, 30, 0), (3, 3, 3)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    (box,), _ = _grounded(b, ground(lmap, "box", (1.0, 1.0)), 1)
    f = _east_frame(2.0)
    k = f.intrinsics
    reply = Inspection("object", SeenObject("box", "a cardboard box", k.cx, k.cy,
                                            text="CABLES + ADAPTERS"), "a box", [], "text")
    _inspected(b, box, f, reply, 2)
    b.apply(Held(box, 3, (3.1, 3.1), (3.1, 3.1), (1.0, 1.0)))
    b.apply(Placed(box, "person", (1.5, 1.0), 5, (1.0, 1.0)))
    view = b.observation(6, 20, np.array([1.0, 1.0]), None).node(box)
    assert view is not None and view.status == "placed"
    texts = [e.text + " " + e.scene_text for e in view.evidence]
    assert any("CABLES + ADAPTERS" in t for t in texts)  # read at step 2, still there
    assert any("picked up" in t for t in texts) and any("put down" in t for t in texts)
    assert [e.step for e in view.evidence] == [2, 3, 5]


def test_a_failed_viewpoint_is_replaced_and_both_nodes_say_why() -> None:
    lmap = _map([(_blob((50, 50, 0), (3, 3, 5)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    (box,), _ = _grounded(b, ground(lmap, "box", (1.0, 1.0)), 1)
    vp = b.viewpoint_of(box)
    assert vp is not None
    before = graph[vp].xy
    what = b.apply(DriveFailed(vp, "no path to the goal (unreachable)", (1.0, 1.0))).said
    after = graph[vp].xy
    assert np.hypot(after[0] - before[0], after[1] - before[1]) > 0.5  # not the failed spot
    assert "moved" in what and "failed" in graph[vp].reason.text
    assert "failed" in graph[box].reason.text
    assert graph[vp].status == "open"


def test_an_object_picked_up_is_not_found_again_where_it_stood() -> None:
    """The map keeps the voxels of where a grasped object stood; a query for it must not
    offer them as a new candidate (a ghost of the object in the hand)."""
    lmap = _map([(_blob((30, 30, 0), (3, 3, 3)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    (box,), _ = _grounded(b, ground(lmap, "box", (1.0, 1.0)), 1)
    b.apply(Held(box, 2, (3.1, 3.1), (3.1, 3.1), (1.0, 1.0)))
    strong, weak = _grounded(b, ground(lmap, "box", (1.0, 1.0)), 3)
    assert strong == [] and weak == [] and len(graph.objects()) == 1
    # another concept there (what a lifted cover hid) is still found
    b2 = EpisodeState(lmap)
    (box2,), _ = _grounded(b2, ground(lmap, "box", (1.0, 1.0)), 1)
    b2.apply(Held(box2, 2, (3.1, 3.1), (3.1, 3.1), (1.0, 1.0)))
    lmap2 = _map([(_blob((30, 30, 0), (3, 3, 3)), _unit(("box", 0.8), ("bag", 0.6)))])
    b2.lmap = lmap2
    found, _ = _grounded(b2, ground(lmap2, "bag", (1.0, 1.0)), 3)
    assert len(found) == 1


def test_details_unreadable_from_afar_move_the_viewpoint_closer() -> None:
    """An inspection whose details were unreadable (too far) moves the object's viewpoint
    about a metre closer, and says so; the evidence carries why nothing was read."""
    lmap = _map([(_blob((60, 20, 0), (3, 3, 5)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    (box,), _ = _grounded(b, ground(lmap, "box", (1.0, 2.0)), 1)
    f = _east_frame(5.0)  # camera at (1, 2), the box 5 m east
    k = f.intrinsics
    reply = Inspection("object", SeenObject("box", "a cardboard box", k.cx, k.cy, legible=False,
                                            why_illegible="too far away"), "a box", [], "text")
    _inspected(b, box, f, reply, 2)
    vp = b.viewpoint_of(box)
    assert vp is not None
    node = graph[box]
    focus = node.focus
    assert focus is not None
    assert math.dist(graph[vp].xy, focus[:2]) <= 5.1 - 1.0 + 1e-6
    assert "moved closer" in node.reason.text
    assert node.evidence[-1].unreadable == "too far away"
    assert "details not readable" in node.evidence[-1].render()


def test_two_things_reported_side_by_side_are_two_nodes() -> None:
    """One reply naming two boxes next to each other gives two nodes, never one node
    shown twice."""
    lmap = _map([(_blob((80, 80, 0), (2, 2, 2)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    _grounded(b, ground(lmap, "box", (1.0, 1.0)), 1)
    (box,) = graph.objects()
    f = _east_frame(2.0)
    k = f.intrinsics
    reply = Inspection("object", SeenObject("box", "a cardboard box", k.cx, k.cy), "a box",
                       [SeenObject("box", "a cardboard box", k.cx + 16, k.cy),
                        SeenObject("box", "a taped-shut box", k.cx + 20, k.cy)], "text")
    seen = _inspected(b, box.name, f, reply, 2)
    assert len({s.node for s in seen}) == 2 and len(graph.objects()) == 3


def _candidates(*nodes: tuple[str, tuple[float, float], dict[str, Any]]
                ) -> tuple[Graph, EpisodeState]:
    """A graph of candidate nodes (name, xy, fields; unverified unless a field says
    otherwise) and its builder over a small map."""
    lmap = _map([(_blob((80, 80, 0), (2, 2, 2)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    for name, xy, fields in nodes:
        graph.add_object(name, xy)
        graph.set(name, **{"role": "candidate", "status": "unverified", **fields})
    return graph, b


def test_a_large_thing_seen_among_small_ones_does_not_take_their_node() -> None:
    """One reply: a shelving unit whose image point lands 0.1 m from a paint can's node,
    and that paint can, reading what the node was read to say. The can is that node;
    the shelving unit a node of its own; no second node for the can."""
    from clue.graph import Evidence

    lmap = _map([(_blob((80, 80, 0), (2, 2, 2)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    for name, xy in (("paint_1", (3.0, 1.0)), ("paint_2", (3.0, 2.0))):
        graph.add_object(name, xy)
        graph.set(name, role="candidate", status="unverified", label="paint",
                  focus=(xy[0], xy[1], 1.0))
    graph.add_evidence("paint_1", Evidence(1, "vlm", "inspected:", scene_text=(
        "white metal paint can; up close: a label reads: INTERIOR MATT")))
    f = _east_frame(2.0)  # at (1, 2, 1) facing +x: 16 px right of centre is y = 1.0
    k = f.intrinsics
    reply = Inspection("object", SeenObject("paint can", "a white metal paint can", k.cx, k.cy),
                       "a paint can",
                       [SeenObject("shelving unit", "grey steel shelving", k.cx + 14.4, k.cy),
                        SeenObject("paint can", "a white metal paint can", k.cx + 16, k.cy,
                                   text="a label reads: INTERIOR MATT")], "text")
    seen = _inspected(b, "paint_2", f, reply, 2)
    assert [s.node for s in seen][1] == "paint_1"
    shelf = graph[seen[0].node]
    assert seen[0].node not in ("paint_1", "paint_2") and shelf.label == "shelving unit"
    assert len(graph.objects()) == 3


def test_a_sighting_reading_word_for_word_what_a_node_read_is_that_node() -> None:
    """A ladder whose map node is only its top (0.8 m off where the VLM's image point
    lands) is the node the VLM read the same sticker on, not a twin; a ladder reading
    something else there is a second ladder."""
    from clue.graph import Evidence

    graph, b = _candidates(
        ("ladder_1", (3.0, 1.8), {"status": "inspected", "label": "ladder",
                                  "focus": (3.0, 1.8, 1.0), "extent": (0.2, 0.2, 0.4)}),
        ("shelf_1", (3.0, 3.0), {"label": "shelf", "focus": (3.0, 3.0, 1.0)}))
    sticker = 'sticker reads "MAX LOAD 150 kg"'
    graph.add_evidence("ladder_1", Evidence(1, "vlm", "inspected:",
                                            scene_text=f"a step ladder; up close: {sticker}"))
    f = _east_frame(2.0)  # at (1, 2, 1) facing +x: 16 px right of centre is y = 1.0
    k = f.intrinsics

    def reply(text: str) -> Inspection:
        return Inspection("object", SeenObject("shelf", "a metal shelf", k.cx - 16, k.cy),
                          "a shelf", [SeenObject("ladder", "a step ladder", k.cx + 16, k.cy,
                                                 text=text)], "text")

    (seen,) = _inspected(b, "shelf_1", f, reply(sticker), 2)
    assert seen.node == "ladder_1" and not seen.new
    (other,) = _inspected(b, "shelf_1", f, reply('sticker reads "MAX LOAD 90 kg"'), 3)
    assert other.new and other.node != "ladder_1"


def test_a_big_thing_seen_far_from_its_focus_but_inside_its_outline_is_that_node() -> None:
    """A bed's map node has its focus at the head; the VLM, looking at something else,
    reports a bed whose image point lands at the foot, 1.4 m from that focus but inside
    the node's outline: the same bed, not a second one."""
    from clue.episode.state import _ObjectMemo

    graph, b = _candidates(
        ("bed_1", (3.0, 3.4), {"label": "bed", "focus": (3.0, 3.4, 0.6),
                               "extent": (1.6, 2.0, 0.6)}),
        ("lamp_1", (3.0, 1.0), {"label": "lamp", "focus": (3.0, 1.0, 1.0)}))
    b.memo["bed_1"] = _ObjectMemo(center=(3.0, 2.6))
    f = _east_frame(2.0)  # at (1, 2, 1) facing +x: the image centre at 2 m is (3, 2)
    k = f.intrinsics
    reply = Inspection("object", SeenObject("lamp", "a brass lamp", k.cx + 16, k.cy), "a lamp",
                       [SeenObject("bed", "a double bed with white sheets", k.cx, k.cy)], "text")
    (seen,) = _inspected(b, "lamp_1", f, reply, 2)
    assert seen.node == "bed_1" and not seen.new
    assert len(graph.objects()) == 2


def test_the_grounding_bench_tells_a_word_that_misses_the_look_from_a_miss(
        tmp_path: Path) -> None:
    """On a small room: everything seen closely is found by its category, except an
    object whose category word shares nothing with its appearance; that one is reported
    as a near miss found again by its appearance (it is in the map)."""
    from clue.bench.grounding import evaluate_grounding

    text = (DATA / "tiny.yaml").read_text()
    assert text.count("category: table\n") == 1
    path = tmp_path / "tiny_renamed.yaml"  # nothing a camera-level encoder sees on a table:
    path.write_text(text.replace("category: table\n", "category: tax return\n"))
    out = evaluate_grounding(str(path))
    assert out["missed_near"] == ["table_1"], out["missed_near"]
    assert out["missed_near_by_look"] == ["table_1"]
    # No map finds it by that word: even its exact appearance feature scores under
    # lambda for "tax return"; everything else seen closely is found.
    assert list(out["unrecognisable"]) == ["table_1"] and out["unrecognisable"]["table_1"] < 0.5
    assert out["recall_near_recognisable"] == 1.0
    assert out["purity"] is not None and out["viewpoint_ok"] == 1.0


def test_the_grounding_bench_counts_what_a_look_at_a_candidate_shows(tmp_path: Path) -> None:
    """Two identical crates stacked are one candidate (nothing in the map parts them);
    inspecting it, the simulated VLM reports the other crate, at its own height, so
    after a look at each candidate every object seen closely is found."""
    from clue.bench.grounding import evaluate_grounding

    path = tmp_path / "tiny_crates.yaml"
    crate = ("  - name: crate_{i}\n    category: crate\n"
             "    shape: {{type: box, size: [0.5, 0.5, 0.4]}}\n"
             "    pose: {{x: 2.5, y: 3.4}}\n    color: brown\n    appearance: wooden crate\n")
    path.write_text((DATA / "tiny.yaml").read_text() + crate.format(i=1)
                    + "    supports: true\n" + crate.format(i=2) + "    on: crate_1\n")
    out = evaluate_grounding(str(path))
    assert len(out["missed_near"]) == 1 and out["missed_near"][0].startswith("crate_")
    assert out["recall_near_after_look"] == 1.0


def test_a_direct_look_at_what_was_read_from_aside_is_a_line_of_its_own() -> None:
    """paint_1 was read beside another can at step 1; inspecting it directly reads the
    same: the reading stays quoted once, and the direct look is a line that says so."""
    from clue.graph import Evidence

    lmap = _map([(_blob((80, 80, 0), (2, 2, 2)), _unit(("box", 1.0)))])
    b = EpisodeState(lmap)
    graph = b.graph
    graph.add_object("paint_1", (3.0, 2.0))
    graph.set("paint_1", role="seen", status="unverified", label="paint can",
              focus=(3.0, 2.0, 1.0))
    read = "white metal paint can; up close: a label reads: EXTERIOR GLOSS"
    graph.add_evidence("paint_1", Evidence(1, "vlm", "seen by the VLM beside the inspected "
                                                     "object:", scene_text=read))
    f = _east_frame(2.0)
    k = f.intrinsics
    reply = Inspection("object", SeenObject("paint can", "white metal paint can", k.cx, k.cy,
                                            text="a label reads: EXTERIOR GLOSS"),
                       "a paint can", [], "text")
    _inspected(b, "paint_1", f, reply, 4)
    ev = graph["paint_1"].evidence
    assert [e.step for e in ev] == [1, 4] and [e.scene_text for e in ev] == [read, ""]
    assert "as read at step 1" in ev[1].text and graph["paint_1"].status == "inspected"


def test_a_frontier_that_goes_and_comes_back_keeps_its_name() -> None:
    """The map's edge by a door moves (the frontier goes), then is back where it was:
    the region there is the same frontier, under the same name; a new one elsewhere
    gets a fresh name."""
    from types import SimpleNamespace

    from clue.planning.grid import FREE, OCCUPIED, UNKNOWN, Grid2D

    data = np.full((40, 80), UNKNOWN, np.int8)
    data[1:39, 1:40] = FREE  # a 4 x 4 m room, seen, its east side open onto the unknown
    data[0, :41] = data[39, :41] = OCCUPIED
    data[:, 0] = OCCUPIED
    grid = Grid2D(data, (0.0, 0.0), 0.1)
    # a camera of 15 m range: the 4 m edge is one piece of frontier (5 m at most)
    config = SimpleNamespace(robot_radius=ROBOT_RADIUS, max_depth=15.0, floor_max=0.1,
                             voxel_size=0.1, robot_height=1.2)
    lmap = SimpleNamespace(grid=lambda: grid, config=config, voxels=[],
                           occupancy=SimpleNamespace(void=lambda: np.zeros(data.shape, bool),
                                                     seen_clear_above=lambda h: data == FREE))
    b = EpisodeState(lmap)  # type: ignore[arg-type]
    graph = b.graph
    robot = np.array([1.5, 2.0])
    b.apply(MapGrew(tuple(robot), viewpoints=False))
    (first,) = b.frontiers
    spot = graph[first].xy
    data[:, 40] = OCCUPIED  # a wall is seen there: no frontier
    b.apply(MapGrew(tuple(robot), viewpoints=False))
    assert b.frontiers == [] and first not in graph
    data[:, 40] = UNKNOWN  # ... and it was a mistake, the edge is back
    b.apply(MapGrew(tuple(robot), viewpoints=False))
    assert b.frontiers == [first] and graph[first].xy == spot
    data[:, 40] = OCCUPIED
    data[1:39, 0] = UNKNOWN  # a frontier on the other side: a name of its own
    b.apply(MapGrew(tuple(robot), viewpoints=False))
    assert len(b.frontiers) == 1 and b.frontiers[0] != first


def test_purity_counts_a_kind_of_the_queried_category() -> None:
    """A "cabinet" candidate on a filing cabinet, or a "chair" one on an armchair, is on
    the kind of thing asked for; a "cabin" is no bin, and a plain chair no armchair."""
    from clue.bench.grounding import _kind_of

    assert _kind_of("filing cabinet", "cabinet") and _kind_of("armchair", "chair")
    assert _kind_of("bin", "bin") and _kind_of("bookshelf", "shelf")
    assert not _kind_of("cabin", "bin") and not _kind_of("chair", "armchair")
    assert not _kind_of("backpack", "bag") and not _kind_of("table", "hall table")


def test_a_viewpoint_is_planned_no_further_than_a_label_is_read_from() -> None:
    """Planned up to 3.7 m off a big thing so that it fits in view, a viewpoint left its
    label unreadable (the simulated VLM, as a camera, reads details within 2.5 m of
    things up to a metre across): the planner's farthest ideal stays inside that."""
    import inspect

    from clue.vlm.sim import SimVLM

    reads = inspect.signature(SimVLM).parameters["detail_range"].default
    assert GroundingConfig().max_view_distance < reads
