"""Maps from recordings: a simulated survey written as a TUM folder and as ROS 1 / ROS 2
bags (``clue world record``) builds the map fused live from the same frames; poses from
/tf and from odometry; every bad input is one clear error; ``clue run --map``."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from clue.app.cli import app
from clue.app.record import MIN_STEP_S, pick_format
from clue.app.recording_map import BagOptions, fuse_recording, open_recording
from clue.config import ClueConfig
from clue.episode.log import read_log
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap, MapFileError
from clue.mapping.survey import survey
from clue.mapping.voxel_map import pack_keys
from clue.recordings import RecordingError
from clue.recordings.rosbag import COLOR_TOPIC, INFO_TOPIC, BagRecording, BagWriter
from clue.recordings.tum import TumRecording, TumWriter, decode_depth, encode_depth
from clue.robot.sim import SimRobot
from clue.ros import RosDataError
from clue.ros.tf import PoseTrack, TfTree, pose_matrix
from clue.types import Frame, Intrinsics, Outcome
from clue.world.scene import load_scene
from clue.world.sim import CameraConfig, SimWorld

pytest.importorskip("rosbags")

TINY = Path(__file__).parent / "data" / "tiny.yaml"


@dataclass
class Recorded:
    world: SimWorld
    frames: list[Frame]
    stamps: list[float]
    live: LanguageMap  # fused as the survey ran, as `clue map build` does
    live_q: LanguageMap  # the same frames with TUM's 16-bit depth
    tum: Path
    bag1: Path
    bag2: Path


class _Tee:
    """Fuses the survey live (as ``clue map build``) and keeps its frames, stamped as
    ``clue world record`` stamps them."""

    def __init__(self, lmap: LanguageMap) -> None:
        self.lmap, self.frames, self.stamps = lmap, [], []
        self.last = -float("inf")

    def add_outcome(self, outcome: Outcome) -> int:
        for f in outcome.frames:
            self.last = max(f.timestamp, self.last + MIN_STEP_S)
            self.stamps.append(self.last)
            self.frames.append(f)
        return self.lmap.add_outcome(outcome)


@pytest.fixture(scope="module")
def rec(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Recorded]:
    tmp = tmp_path_factory.mktemp("rec")
    # A quarter of the default camera's pixels: the same survey (45 frames) in a quarter
    # of the time.
    with SimWorld(load_scene(TINY), CameraConfig(width=160, height=120)) as world:
        tee = _Tee(LanguageMap(SimEncoder(world.truth, seed=0)))
        survey(SimRobot(world), tee, world.occupancy())
        live_q = LanguageMap(SimEncoder(world.truth, seed=0))
        for f in tee.frames:
            live_q.add_frame(replace(f, depth=decode_depth(encode_depth(f.depth)[0])))
        tum = TumWriter(tmp / "tum")
        bag1, bag2 = BagWriter(tmp / "s.bag", 1), BagWriter(tmp / "s2", 2)
        for f, t in zip(tee.frames, tee.stamps, strict=True):
            for w in (tum, bag1, bag2):
                w.write(f, t)
        for w in (tum, bag1, bag2):
            w.close()
        yield Recorded(world, tee.frames, tee.stamps, tee.lmap, live_q, tmp / "tum",
                       tmp / "s.bag", tmp / "s2")


def _sim_map(rec: Recorded, recording: TumRecording | BagRecording) -> LanguageMap:
    lmap = LanguageMap(SimEncoder(rec.world.truth, seed=0))
    stats = fuse_recording(lmap, recording)
    assert stats.frames == len(rec.frames) and stats.skipped == 0
    return lmap


def _same_map(a: LanguageMap, b: LanguageMap) -> None:
    """Same voxels, hits and grid; features equal within float16 rounding."""
    ka, kb = pack_keys(a.voxels.coords), pack_keys(b.voxels.coords)
    assert len(ka) == len(kb) and (np.sort(ka) == np.sort(kb)).all()
    oa, ob = np.argsort(ka), np.argsort(kb)
    assert (a.voxels.hits[oa] == b.voxels.hits[ob]).all()
    fa = a.voxels.features[oa].astype(np.float32)
    fb = b.voxels.features[ob].astype(np.float32)
    assert np.allclose(fa, fb, rtol=2**-10, atol=2**-14)
    assert (a.grid().data == b.grid().data).all()


def _bag(path: Path, odom: str | None = None, **kw: str) -> BagRecording:
    return BagRecording(path, odom_topic=odom, **kw)


# --------------------------------------------------------------------------- same map


@pytest.mark.parametrize(("which", "odom"), [("bag1", None), ("bag2", "/odom")])
def test_a_map_from_a_bag_is_the_map_fused_live(rec: Recorded, which: str,
                                                odom: str | None) -> None:
    """Bags carry exact float32 depth: the map is the live one, voxel for voxel."""
    _same_map(rec.live, _sim_map(rec, _bag(getattr(rec, which), odom)))


def test_a_map_from_a_tum_folder_is_the_map_fused_live_from_16_bit_depth(rec: Recorded
                                                                         ) -> None:
    """TUM depth is quantised to 0.2 mm: the map equals the live map fused from the same
    quantised depth. Against the live map of exact depth most voxels agree (95 % here);
    not all, because the scene's floor and walls lie exactly on voxel faces (z = 0,
    x = 6, ...), where a 0.1 mm shift moves a point to the neighbouring voxel."""
    lmap = _sim_map(rec, TumRecording(rec.tum))
    _same_map(rec.live_q, lmap)
    ka, kb = pack_keys(rec.live.voxels.coords), pack_keys(lmap.voxels.coords)
    shared = len(np.intersect1d(ka, kb)) / len(np.union1d(ka, kb))
    assert shared > 0.9


@pytest.mark.parametrize("which", ["bag1", "bag2"])
def test_poses_from_tf_and_from_odometry_agree_with_the_live_frames(rec: Recorded,
                                                                    which: str) -> None:
    """/tf chains map -> base_link -> optical frame; /odom gives base_link in map, times
    the base -> camera link of /tf. Both are the simulator's cam_to_world."""
    for odom in (None, "/odom"):
        got = list(_bag(getattr(rec, which), odom).frames())
        assert len(got) == len(rec.frames)
        for f, g in zip(rec.frames, got, strict=True):
            assert np.allclose(f.cam_to_world, g.cam_to_world, atol=1e-12)
            assert g.intrinsics == f.intrinsics and (g.rgb == f.rgb).all()
            assert (g.depth == f.depth).all() and g.instance is not None
            assert (g.instance == f.instance).all()


def test_tf_links_are_interpolated_and_frames_without_a_pose_are_counted() -> None:
    track = PoseTrack()
    track.add(0.0, pose_matrix([0, 0, 0], [0, 0, 0, 1]))
    track.add(1.0, pose_matrix([2, 0, 0], [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)]))
    mid = track.at(0.5, max_dt=0.6)
    assert mid is not None and np.allclose(mid[:3, 3], [1, 0, 0])
    assert np.isclose(np.arctan2(mid[1, 0], mid[0, 0]), np.pi / 4)  # half the turn
    # as tf2 does: between two samples, interpolated however far apart they are
    assert np.allclose(track.at(0.5, max_dt=0.01)[:3, 3], [1, 0, 0])
    # beyond the last sample: the nearest only within max_dt (tf2 never extrapolates)
    assert track.at(1.3, max_dt=0.2) is None
    assert np.allclose(track.at(1.1, max_dt=0.2)[:3, 3], [2, 0, 0])
    near = track.at(0.95, max_dt=0.1, interpolate=False)
    assert near is not None and np.allclose(near[:3, 3], [2, 0, 0])
    assert track.at(0.5, max_dt=0.4, interpolate=False) is None  # TUM: the nearest only
    tree = TfTree()
    tree.add("map", "base", 0.0, np.eye(4))
    tree.add("base", "cam", 0.0, pose_matrix([0, 0, 1], [0, 0, 0, 1]), static=True)
    got = tree.lookup("map", "cam", 0.01, 0.02)
    assert got is not None and np.allclose(got[:3, 3], [0, 0, 1])
    assert tree.lookup("map", "cam", 5.0, 0.02) is None
    with pytest.raises(RosDataError, match="no frame 'odom'"):
        tree.check_connected("odom", "cam")


# --------------------------------------------------------------------------- errors

K = Intrinsics.from_fov(64, 48, 90.0)


def _frame(depth_shape: tuple[int, int] = (48, 64)) -> Frame:
    t = np.eye(4)
    t[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]  # level, facing +x
    t[:3, 3] = [0, 0, 1]
    return Frame(rgb=np.full((48, 64, 3), 90, np.uint8),
                 depth=np.full(depth_shape, 2.0, np.float32), intrinsics=K, cam_to_world=t)


def _small_bag(path: Path, ros: int, n: int = 3, pose_for: set[int] | None = None,
               depth_shape: tuple[int, int] = (48, 64)) -> Path:
    w = BagWriter(path, ros)
    for i in range(n):
        w.write(_frame(depth_shape), 1.0 + i, with_pose=pose_for is None or i in pose_for)
    w.close()
    return path


@pytest.mark.parametrize("ros", [1, 2])
def test_a_missing_topic_is_one_error_naming_it(tmp_path: Path, ros: int) -> None:
    bag = _small_bag(tmp_path / ("a.bag" if ros == 1 else "a"), ros)
    with pytest.raises(RecordingError, match=r"no topic '/nope' \(--depth-topic\).*"
                                             r"/camera/color/image_raw \(sensor_msgs/msg/Image"):
        _bag(bag, depth_topic="/nope")
    with pytest.raises(RecordingError, match=r"no topic '/wheels' \(--odom\)"):
        _bag(bag, "/wheels")
    with pytest.raises(RecordingError, match=r"'/odom' \(--color-topic\) holds "
                                             "nav_msgs/msg/Odometry"):
        _bag(bag, color_topic="/odom")
    with pytest.raises(RecordingError, match="/tf has no frame 'world'"):
        _bag(bag, fixed_frame="world")


@pytest.mark.parametrize("ros", [1, 2])
def test_frames_without_a_pose_are_skipped_and_counted_or_an_error(tmp_path: Path,
                                                                   ros: int) -> None:
    bag = _small_bag(tmp_path / ("p.bag" if ros == 1 else "p"), ros, n=4, pose_for={0, 1})
    for odom in (None, "/odom"):
        r = _bag(bag, odom)
        got = list(r.frames())
        assert len(got) == 2 and r.stats.no_pose == 2 and r.stats.images == 4
        assert r.stats.summary(r.max_dt) \
            == "2/4 frames; skipped 2 without a pose (nearest 1 s away) within 0.02 s"
    tum = _small_tum(tmp_path / "t", n=2)  # poses 10 s after every image: none usable
    gt = tum / "groundtruth.txt"
    gt.write_text("".join(f"{float(ln.split()[0]) + 10} {ln.split(' ', 1)[1]}\n"
                          for ln in gt.read_text().splitlines() if not ln.startswith("#")))
    with pytest.raises(RecordingError, match=r"no usable frame \(0/2 frames; skipped 2 without "
                                             r"a pose \(nearest 9 s away\) within 0.02 s\); "
                                             r"check the pose source"):
        fuse_recording(LanguageMap(SimEncoder()), TumRecording(tum))


@pytest.mark.parametrize("ros", [1, 2])
def test_depth_of_another_size_than_colour_is_one_error(tmp_path: Path, ros: int) -> None:
    bag = _small_bag(tmp_path / ("d.bag" if ros == 1 else "d"), ros, depth_shape=(24, 32))
    with pytest.raises(RecordingError, match=r"/camera/depth/image_raw images are 32x24 px, "
                                             r"the colour images .* 64x48"):
        list(_bag(bag).frames())


def _small_tum(folder: Path, n: int = 3) -> Path:
    w = TumWriter(folder)
    for i in range(n):
        w.write(_frame(), 1.0 + i)
    w.close()
    return folder


def test_tum_errors_name_the_file_and_line(tmp_path: Path) -> None:
    tum = _small_tum(tmp_path / "t")
    assert len(list(TumRecording(tum).frames())) == 3
    gt = tum / "groundtruth.txt"
    lines = gt.read_text().splitlines()
    gt.write_text("\n".join([*lines[:3], "2.0 1 2 3 0 0 0", *lines[4:]]) + "\n")
    with pytest.raises(RecordingError, match=r"groundtruth.txt line 4: expected 'timestamp tx ty "
                                             r"tz qx qy qz qw', got '2.0 1 2 3 0 0 0'"):
        TumRecording(tum)
    gt.write_text("\n".join([*lines[:3], "2.0 1 2 3 0 0 0 zero", *lines[4:]]) + "\n")
    with pytest.raises(RecordingError, match=r"line 4: expected .*\(numbers\)"):
        TumRecording(tum)
    gt.write_text("\n".join(lines) + "\n")
    (tum / "rgb.txt").write_text("1.000000\n")
    with pytest.raises(RecordingError, match=r"rgb.txt line 1: expected 'timestamp filename'"):
        TumRecording(tum)
    (tum / "rgb.txt").write_text("1.000000 rgb/missing.png\n")
    with pytest.raises(RecordingError, match=r"missing.png \(listed in .*rgb.txt line 1\): no "
                                             "such file"):
        list(TumRecording(tum).frames())


def test_tum_needs_intrinsics_and_same_size_depth(tmp_path: Path) -> None:
    from PIL import Image

    tum = _small_tum(tmp_path / "t")
    (tum / "camera.yaml").unlink()
    with pytest.raises(RecordingError, match=r"does not record the camera's intrinsics; pass "
                                             r"--intrinsics fx,fy,cx,cy"):
        TumRecording(tum)
    got = list(TumRecording(tum, intrinsics="32,32,31.5,23.5").frames())
    k = got[0].intrinsics
    assert (k.fx, k.fy, k.cx, k.cy, k.width, k.height) == (32, 32, 31.5, 23.5, 64, 48)
    assert float(got[0].depth[0, 0]) == 2.0
    with pytest.raises(RecordingError, match=r"--intrinsics: expected four finite numbers"):
        TumRecording(tum, intrinsics="32,32")
    name = (tum / "depth.txt").read_text().splitlines()[-1].split()[1]
    Image.fromarray(np.zeros((24, 32), np.uint16)).save(tum / name)
    with pytest.raises(RecordingError, match=r"depth.txt line \d+\) is 32x24 px, its colour "
                                             r"image .* 64x48"):
        list(TumRecording(tum, intrinsics="32,32,31.5,23.5").frames())


def test_a_bag_that_does_not_open_and_the_cli_errors(tmp_path: Path) -> None:
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"not a bag at all")
    with pytest.raises(RecordingError, match=r"junk.bag: cannot open the bag"):
        _bag(junk)
    runner = CliRunner()
    for args, want in [
        (["--rosbag", str(junk)], "cannot open the bag"),
        (["--tum", str(tmp_path / "none")], "no such folder"),
        ([], "give ENV"),
        (["--rosbag", str(junk), "--tum", str(tmp_path)], "give one recording"),
        (["--tum", str(_small_tum(tmp_path / "t"))], "how should the frames be encoded"),
        ([str(TINY), "--tum", str(tmp_path / "t")], "carries no instance masks"),
    ]:
        res = runner.invoke(app, ["map", "build", *args, "--out", str(tmp_path / "x.map")])
        assert res.exit_code == 2, (args, res.output)
        assert want in " ".join(res.output.split()) and "Traceback" not in res.output
    assert not (tmp_path / "x.map").exists()


def test_the_output_format_follows_the_option_or_the_suffix() -> None:
    assert pick_format(Path("a.bag"), None) == "rosbag1"
    assert pick_format(Path("a"), None) == "tum"
    assert pick_format(Path("a.bag"), "rosbag2") == "rosbag2"
    assert BagOptions(COLOR_TOPIC, None, INFO_TOPIC, "map", None, None).fixed_frame == "map"
    with pytest.raises(RecordingError, match="--intrinsics is for TUM"):
        open_recording(None, Path("x.bag"), 0.02, "1,1,1,1")


# --------------------------------------------------------------------------- commands


def test_clue_world_record_then_map_build_then_run_from_the_map(rec: Recorded,
                                                                tmp_path: Path) -> None:
    """What a user does: record the survey, build its map from the bag (the map
    `clue map build` fuses live, voxel for voxel), query it, start an episode from it.
    Spacing 100 m: the look-around at the start only (12 frames), to be quick."""
    runner = CliRunner()
    bag = tmp_path / "tiny.bag"
    res = runner.invoke(app, ["world", "record", str(TINY), "--out", str(bag),
                              "--spacing", "100"])
    assert res.exit_code == 0, res.output
    assert "12 frames from 0/0 waypoints" in res.output and "rosbag1" in res.output
    live, out = tmp_path / "live.map", tmp_path / "tiny.map"
    res = runner.invoke(app, ["map", "build", str(TINY), "--spacing", "100", "--out", str(live),
                              "-q"])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["map", "build", str(TINY), "--rosbag", str(bag), "--odom", "/odom",
                              "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    # rich wraps the line where the tmp path is long: compare the words
    assert "12/12 frames fused" in " ".join(res.output.split())
    _same_map(LanguageMap.load(live), LanguageMap.load(out))
    res = runner.invoke(app, ["map", "query", str(out), "barrel"])
    assert res.exit_code == 0 and "barrel" in res.output

    from clue.app.run import prior_language_map

    m0 = prior_language_map(out, rec.world, ClueConfig())
    assert len(m0.voxels) == len(LanguageMap.load(live).voxels) and m0.frames == 12

    # The episode from that map, through the CLI: the map is M0 and the log says so.
    res = runner.invoke(app, ["run", "find a barrel", "--env", str(TINY), "--map", str(out),
                              "--budget", "2", "--log", str(tmp_path / "runs"), "-q"])
    assert res.exit_code == 0, res.output  # a budget that runs out is no error
    start = read_log(next((tmp_path / "runs").glob("*.jsonl")))[0]
    assert start["type"] == "start" and start["prior_map"] == str(out)
    assert start["config"]["episode"]["budget"] == 2


def test_a_map_from_a_recording_is_built_from_the_config(rec: Recorded,
                                                          tmp_path: Path) -> None:
    """--set map.* reaches a map from a recording as it does a surveyed one, and the
    config is kept in its header; the bag map with the settings of the live map is it."""
    out = tmp_path / "coarse.map"
    res = CliRunner().invoke(app, ["map", "build", str(TINY), "--rosbag", str(rec.bag1),
                                   "--set", "map.voxel_size=0.2", "--seed", "3",
                                   "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    m = LanguageMap.load(out)
    assert m.config.voxel_size == 0.2 and m.settings is not None
    assert m.settings["map"]["voxel_size"] == 0.2 and m.settings["seed"] == 3
    assert m.encoder.name == "sim" and m.settings["encoder"]["name"] == "sim"
    # the scene's camera range and grid fill the unset map settings, as live
    assert m.config.max_depth == rec.world.camera_config.max_depth
    assert len(m.voxels) < len(rec.live.voxels)  # 0.2 m voxels: fewer than at 0.1 m
    res = CliRunner().invoke(app, ["map", "build", str(TINY), "--rosbag", str(rec.bag1),
                                   "--set", "map.voxl_size=0.2", "--out", str(out), "-q"])
    assert res.exit_code == 2 and "did you mean 'map.voxel_size'" in res.output
    assert "Traceback" not in res.output


def test_a_map_from_a_real_recording_takes_the_config_encoder(tmp_path: Path) -> None:
    """A recording without ENV is encoded by the config's encoder (--clip DIR, or
    encoder.name/encoder.path by --set); ENV with a real encoder is one clear error."""
    from clue.mapping.encoders.hf_clip import tiny_clip

    clip = tiny_clip(tmp_path / "clip")
    tum = _small_tum(tmp_path / "t")
    out = tmp_path / "real.map"
    res = CliRunner().invoke(app, ["map", "build", "--tum", str(tum), "--set",
                                   "encoder.name=clip", "--set", f"encoder.path={clip}",
                                   "--set", "map.voxel_size=0.25", "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    m = LanguageMap.load(out)
    assert m.encoder.name == "clip" and m.config.voxel_size == 0.25
    assert m.config.max_depth == 10.0 and m.config.grid_resolution == 0.1  # no scene
    assert m.settings is not None and m.settings["encoder"]["path"] == str(clip)
    res = CliRunner().invoke(app, ["map", "build", str(TINY), "--tum", str(tum), "--clip",
                                   str(clip), "--out", str(tmp_path / "x.map"), "-q"])
    assert res.exit_code == 2 and "leave ENV out" in " ".join(res.output.split())


def test_clue_run_map_refuses_a_map_of_another_encoder(rec: Recorded, tmp_path: Path) -> None:
    from clue.app.run import prior_language_map
    from clue.mapping.encoders.hf_clip import HFClipEncoder, tiny_clip

    enc = HFClipEncoder(tiny_clip(tmp_path / "clip"))
    path = LanguageMap(enc).save(tmp_path / "clip.map")
    with pytest.raises(MapFileError, match=r"--map .*built with the 'clip' encoder, not 'sim'.*"
                                           r"clue map build ENV"):
        prior_language_map(path, rec.world.truth, ClueConfig())
    res = CliRunner().invoke(app, ["run", "find a barrel", "--env", str(TINY), "--map", str(path),
                                   "--log", str(tmp_path / "runs"), "-q"])
    assert res.exit_code != 0 and isinstance(res.exception, MapFileError)


# --------------------------------------------------------------------------- realistic bags
# What trying a real robot's bag showed (issue 29): compressed image topics, a map -> odom
# published later than the frames, most frames dropped without a word, the encoder's
# settings out of reach, and a relative --clip path recorded as it was given.


@pytest.mark.parametrize("ros", [1, 2])
def test_compressed_image_topics_are_read(tmp_path: Path, ros: int) -> None:
    from clue.recordings.rosbag import COMPRESSED_COLOR_TOPIC, COMPRESSED_DEPTH_TOPIC

    frame = _frame()
    frame.rgb[10:20, 5:30] = (200, 30, 40)
    frame.depth[:, 32:] = 4.5
    w = BagWriter(tmp_path / ("c.bag" if ros == 1 else "c"), ros, compressed=True)
    for i in range(3):
        w.write(frame, 1.0 + i)
    w.close()
    r = BagRecording(tmp_path / ("c.bag" if ros == 1 else "c"),
                     color_topic=COMPRESSED_COLOR_TOPIC, depth_topic=COMPRESSED_DEPTH_TOPIC)
    got = list(r.frames())
    assert len(got) == 3
    assert (got[0].rgb == frame.rgb).all()  # PNG: lossless
    # compressedDepth's default quantisation: steps of depth² / 10100 m
    assert np.allclose(got[0].depth, frame.depth, atol=4.5**2 / 10100)
    with pytest.raises(RecordingError, match=r"holds sensor_msgs/msg/CompressedImage, not "
                                             r"sensor_msgs/msg/CameraInfo"):
        BagRecording(tmp_path / ("c.bag" if ros == 1 else "c"), info_topic=COMPRESSED_COLOR_TOPIC,
                     color_topic=COMPRESSED_COLOR_TOPIC, depth_topic=COMPRESSED_DEPTH_TOPIC)


def _drifting_bag(path: Path, n: int, tf_delay: float) -> Path:
    """Frames at 10 Hz with odom -> base_link at each frame's stamp, and map -> odom
    (drifting 0.1 m/s along x, as a localiser corrects odometry) published ``tf_delay``
    s after each frame, as AMCL publishes it."""
    w = BagWriter(path, 2)
    base = np.eye(4)
    cam = _frame().cam_to_world
    for i in range(n):
        t = 1.0 + 0.1 * i
        w.write(_frame(), t, with_pose=False)
        w.write_transform(t, "odom", "base_link", base)
        w.write_transform(t, "base_link", "camera_color_optical_frame", cam)
        drift = np.eye(4)
        drift[0, 3] = 0.1 * (t + tf_delay)
        w.write_transform(t + tf_delay, "map", "odom", drift)
    w.close()
    return path


def test_a_late_map_to_odom_is_interpolated_as_tf2_does(tmp_path: Path) -> None:
    """map -> odom 50 ms after each frame once dropped all but a few frames (none of its
    samples lay within 20 ms of a frame); tf2 interpolates between the samples around
    each frame, and so does the reader: only the frame before the first sample is
    left, and the summary says so."""
    r = BagRecording(_drifting_bag(tmp_path / "late", 20, 0.05))
    got = list(r.frames())
    assert len(got) == 19 and r.stats.no_pose == 1
    for f in got:  # the interpolated drift, exactly (it is linear in time)
        assert np.isclose(f.cam_to_world[0, 3], 0.1 * f.timestamp, atol=1e-9)
    assert r.stats.summary(r.max_dt) == \
        "19/20 frames; skipped 1 without a pose (nearest 0.05 s away) within 0.02 s"


def test_a_bag_whose_frames_are_mostly_unusable_fails_saying_why(tmp_path: Path) -> None:
    bag = _small_bag(tmp_path / "few", 2, n=5, pose_for={0, 1})  # 3 of 5 without a pose
    res = CliRunner().invoke(app, ["map", "build", "--rosbag", str(bag), "--clip",
                                   str(_clip(tmp_path)), "--out", str(tmp_path / "m.map"), "-q"])
    assert res.exit_code == 2
    text = " ".join(res.output.split())
    assert "most frames are unusable (2/5 frames; skipped 3 without a pose (nearest 1 s " \
           "away) within 0.02 s)" in text
    assert not (tmp_path / "m.map").exists()


def _clip(tmp_path: Path) -> Path:
    from clue.mapping.encoders.hf_clip import tiny_clip

    path = tmp_path / "models" / "clip"
    return path if (path / "config.json").is_file() else tiny_clip(path)


def test_the_encoders_settings_come_from_the_cli_and_the_config(tmp_path: Path) -> None:
    bag = _small_bag(tmp_path / "b", 2, n=4)
    clip = _clip(tmp_path)
    out = tmp_path / "set.map"
    res = CliRunner().invoke(app, ["map", "build", "--rosbag", str(bag), "--clip", str(clip),
                                   "--set", "encoder.batch=3", "--set", "encoder.cell=4",
                                   "--set", "encoder.dtype=bfloat16", "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    spec = LanguageMap.load(out).encoder.spec()
    assert (spec["batch"], spec["cell"], spec["dtype"], spec["device"]) == (3, 4, "bfloat16",
                                                                            "cpu")
    res = CliRunner().invoke(app, ["map", "build", "--rosbag", str(bag), "--clip", str(clip),
                                   "--set", "encoder.device=nowhere", "--out",
                                   str(tmp_path / "x.map"), "-q"])
    assert res.exit_code == 2 and "device 'nowhere'" in " ".join(res.output.split())
    res = CliRunner().invoke(app, ["map", "build", "--rosbag", str(bag), "--clip", str(clip),
                                   "--set", "encoder.dtype=int8", "--out", str(tmp_path / "y.map")])
    assert res.exit_code == 2 and "encoder.dtype: 'int8'" in " ".join(res.output.split())


def test_batched_frames_encode_as_one_at_a_time(tmp_path: Path) -> None:
    from clue.mapping.encoders.hf_clip import HFClipEncoder

    frames = [_frame() for _ in range(3)]
    for i, f in enumerate(frames):
        f.rgb[:, : 10 * (i + 1)] = (30 * i, 200, 90)
    one = HFClipEncoder(_clip(tmp_path))
    many = HFClipEncoder(_clip(tmp_path), batch=3)
    for a, b in zip([one.encode_frame(f) for f in frames], many.encode_frames(frames),
                    strict=True):
        assert np.allclose(a.dense(), b.dense(), atol=1e-5)


def test_a_relative_clip_path_works_from_another_folder(tmp_path: Path,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    bag = _small_bag(tmp_path / "b", 2, n=3)
    _clip(tmp_path)
    monkeypatch.chdir(tmp_path)
    res = CliRunner().invoke(app, ["map", "build", "--rosbag", "b", "--clip", "models/clip",
                                   "--out", "rel.map", "-q"])
    assert res.exit_code == 0, res.output
    assert LanguageMap.load(tmp_path / "rel.map").encoder.spec()["path"] == \
        str(tmp_path / "models" / "clip")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    res = CliRunner().invoke(app, ["map", "query", "../rel.map", "barrel"])
    assert res.exit_code == 0, res.output
    # the weights moved (another machine): --set encoder.path says where they are now
    (tmp_path / "models").rename(tmp_path / "weights")
    res = CliRunner().invoke(app, ["map", "query", "../rel.map", "barrel"])
    assert res.exit_code == 2 and "cannot rebuild the map's encoder" in res.output
    res = CliRunner().invoke(app, ["map", "query", "../rel.map", "barrel", "--set",
                                   "encoder.path=../weights/clip"])
    assert res.exit_code == 0, res.output
    assert bag.exists()
