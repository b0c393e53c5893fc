"""The transformers CLIP encoder on a tiny randomly initialised model written to a tmp
folder: dense MaskCLIP features the size of the frame, text embeddings from the weights
on disk, a map built and queried with it end to end, and query settings that travel
with the map file."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from clue.grounding import ground
from clue.mapping.encoders import make_encoder
from clue.mapping.encoders.base import QuerySettings
from clue.mapping.encoders.hf_clip import HFClipEncoder, tiny_clip
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap
from clue.mapping.query import QueryConfig
from clue.types import Frame, Intrinsics, Pose2D

TINY = Path(__file__).parent / "data" / "tiny.yaml"


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tiny_clip(tmp_path_factory.mktemp("clip"))


@pytest.fixture(scope="module")
def enc(model_dir: Path) -> HFClipEncoder:
    e = make_encoder("clip", path=model_dir)
    assert isinstance(e, HFClipEncoder)
    return e


def _frame(h: int, w: int, seed: int = 0) -> Frame:
    rgb = np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)
    return Frame(rgb=rgb, depth=np.full((h, w), 2.0, np.float32),
                 intrinsics=Intrinsics.from_fov(w, h, 90.0), cam_to_world=np.eye(4))


def test_dense_features_cover_the_frame_unit_norm_and_deterministic(enc: HFClipEncoder) -> None:
    f = _frame(48, 64)
    a, b = enc.encode_frame(f), enc.encode_frame(f)
    assert a.shape == (48, 64) and a.dim == enc.dim == 16
    assert np.array_equal(a.table, b.table) and np.array_equal(a.index, b.index)
    dense = a.dense()
    assert np.allclose(np.linalg.norm(dense, axis=2), 1.0, atol=1e-5)
    # The aspect is kept: the 32 px model sees 32 x 43 -> 4 x 5 patches of 8 px
    # (rounded to whole patches), and the features vary over the frame.
    assert enc.input_size(48, 64) == (32, 40)
    assert np.unique(a.table.round(4), axis=0).shape[0] > 20
    assert not np.allclose(a.table, enc.encode_frame(_frame(48, 64, seed=1)).table)
    # Coarser cells: the same features, fewer table rows.
    coarse = make_encoder("clip", path=enc.path, cell=4).encode_frame(f)
    assert coarse.shape == (48, 64) and len(coarse.table) == 12 * 16
    assert np.allclose(np.linalg.norm(coarse.table, axis=1), 1.0, atol=1e-5)


def test_text_embeddings_come_from_the_weights_on_disk(enc: HFClipEncoder,
                                                       model_dir: Path) -> None:
    import torch
    from transformers import CLIPModel, CLIPTokenizer

    texts = ["a barrel", "floor", "a red backpack on the chair"]
    e = enc.encode_text(texts)
    assert e.shape == (3, 16) and np.allclose(np.linalg.norm(e, axis=1), 1.0, atol=1e-5)
    assert enc.encode_text([]).shape == (0, 16)
    model = CLIPModel.from_pretrained(str(model_dir), local_files_only=True).eval()
    tok = CLIPTokenizer.from_pretrained(str(model_dir), local_files_only=True)
    with torch.no_grad():
        t = tok(texts, padding=True, return_tensors="pt")
        out = model.get_text_features(**t)
        ref = out if isinstance(out, torch.Tensor) else out.pooler_output
    ref = ref.numpy() / np.linalg.norm(ref.numpy(), axis=1, keepdims=True)
    assert np.allclose(e, ref, atol=1e-5)
    assert not np.allclose(e[0], e[1])


def test_maskclip_skips_the_last_blocks_token_mixing(tmp_path: Path) -> None:
    """With one ViT block the only mixing between patches is that block's attention,
    which MaskCLIP skips: a patch's feature then depends on its own pixels alone, so
    repainting one patch leaves the features of patches two or more away unchanged (the
    bilinear upsampling spreads a patch into its neighbours only)."""
    one = HFClipEncoder(tiny_clip(tmp_path / "one", layers=1))
    two = HFClipEncoder(tiny_clip(tmp_path / "two", layers=2))
    f = _frame(32, 32)
    g = _frame(32, 32)
    g.rgb[:8, :8] = 255 - g.rgb[:8, :8]  # patch (0, 0) of the 4 x 4 grid
    far = (slice(16, 32), slice(16, 32))  # patches (2..3, 2..3)
    for enc, mixes in ((one, False), (two, True)):
        a, b = enc.encode_frame(f).dense(), enc.encode_frame(g).dense()
        assert not np.allclose(a[:4, :4], b[:4, :4], atol=1e-4)
        assert np.allclose(a[far], b[far], atol=1e-5) != mixes


def test_siglip_dense_features_are_its_attention_pooling_per_patch(tmp_path: Path) -> None:
    """SigLIP pools with a probe that attends to the patches; the dense feature is the
    head applied as if the probe attended to one patch alone. On a one-patch image the
    probe can only attend to that patch, so the dense feature is the pooled image
    embedding exactly; the text side is the model's, over texts padded to full length."""
    import torch
    from transformers import AutoTokenizer, SiglipModel

    path = tiny_clip(tmp_path / "siglip", kind="siglip", image_size=8, patch=8)
    enc = HFClipEncoder(path)
    assert enc.kind == "siglip" and enc.dim == 16
    f = _frame(8, 8)
    dense = enc.encode_frame(f)
    assert dense.shape == (8, 8) and np.allclose(dense.table, dense.table[0], atol=1e-6)
    model = SiglipModel.from_pretrained(str(path), local_files_only=True).eval()
    x = torch.from_numpy(f.rgb).permute(2, 0, 1)[None].float() / 255.0
    with torch.no_grad():
        pooled = model.get_image_features(pixel_values=(x - 0.5) / 0.5).pooler_output[0].numpy()
    assert np.allclose(dense.table[0], pooled / np.linalg.norm(pooled), atol=1e-5)
    tok = AutoTokenizer.from_pretrained(str(path), local_files_only=True)
    texts = ["a barrel", "floor"]
    with torch.no_grad():
        ids = tok(texts, padding="max_length", max_length=32, return_tensors="pt")["input_ids"]
        ref = model.get_text_features(input_ids=ids).pooler_output.numpy()
    assert np.allclose(enc.encode_text(texts), ref / np.linalg.norm(ref, axis=1, keepdims=True),
                       atol=1e-5)
    # Larger frames: a patch grid, upsampled to the frame.
    big = enc.encode_frame(_frame(24, 40))
    assert big.shape == (24, 40) and np.unique(big.table.round(4), axis=0).shape[0] > 20


def test_a_map_built_with_the_tiny_model_answers_a_query(enc: HFClipEncoder) -> None:
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(TINY)) as world:
        s = world.scene.robot_start
        frames = [world.render(Pose2D(s.x, s.y, k * math.tau / 3)) for k in range(3)]
    lmap = LanguageMap(enc)
    assert lmap.add_frames(frames) == 3 and len(lmap.voxels) > 100
    cfg = lmap.query_config()
    assert cfg.temperature == pytest.approx(enc.query_defaults().temperature)
    r = lmap.query("barrel")
    assert r.confidence.shape == (len(lmap.voxels),)
    # kappa is the softmax of the voxel-text cosines at the encoder's temperature
    feats = lmap.voxels.features.astype(np.float32)
    feats /= np.linalg.norm(feats, axis=1, keepdims=True)
    sims = feats @ enc.encode_text(["barrel", *cfg.backgrounds_for("barrel")]).T
    z = np.exp((sims - sims.max(axis=1, keepdims=True)) / cfg.temperature)
    assert np.allclose(r.confidence, z[:, 0] / z.sum(axis=1), atol=2e-3)
    # below every voxel's confidence: all are kept, and they cluster into objects
    low = lmap.query("barrel", QueryConfig(temperature=cfg.temperature,
                                           threshold=float(r.confidence.min()) - 1e-3))
    assert len(low.retained) == len(lmap.voxels) and low.clusters
    g = ground(lmap, "barrel", (s.x, s.y))
    assert g.query is not None and np.array_equal(g.query.confidence, r.confidence)


def test_missing_model_folder_is_one_clear_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"no CLIP model folder at .*nowhere"):
        make_encoder("clip", path=tmp_path / "nowhere")
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "config.json").write_text(json.dumps({"model_type": "bert"}))
    with pytest.raises(ValueError, match="'bert' model"):
        make_encoder("clip", path=tmp_path / "other")


def test_a_saved_map_queries_with_the_temperature_it_recorded(enc: HFClipEncoder,
                                                              tmp_path: Path) -> None:
    lmap = LanguageMap(make_encoder("clip", path=enc.path, temperature=0.02,
                                    background=["thing", "wall"]))
    lmap.add_frame(_frame(48, 64))
    path = lmap.save(tmp_path / "clip.map")
    header = json.loads(np.load(path)["header"].tobytes().decode())
    assert header["query"] == {"temperature": 0.02, "background": ["thing", "wall"]}
    back = LanguageMap.load(path)
    assert back.query_settings == QuerySettings(0.02, ("thing", "wall"))
    want = back.query("barrel", QueryConfig(temperature=0.02, background=("thing", "wall")))
    assert np.array_equal(back.query("barrel").confidence, want.confidence)
    assert not np.allclose(back.query("barrel", QueryConfig()).confidence, want.confidence)
    # The file's settings win over the encoder's: a map is queried as it was saved,
    # also through an encoder given at load time.
    back = LanguageMap.load(path, encoder=enc)
    assert back.query_settings.temperature == 0.02 and enc.query_defaults().temperature != 0.02


def test_the_sim_encoder_keeps_its_query_defaults(tmp_path: Path) -> None:
    """Episodes on the simulator query exactly as before: 0.1 and the old background."""
    assert SimEncoder().query_defaults() == QuerySettings(0.1, ("object", "ground", "wall",
                                                                "floor"))
    lmap = LanguageMap(SimEncoder())
    assert lmap.query_config() == QueryConfig()
    back = LanguageMap.load(lmap.save(tmp_path / "sim.map"))
    assert back.query_config() == QueryConfig()


def test_bench_perf_times_the_clip_encoder() -> None:
    from clue.bench.perf import perf_sections
    from clue.bench.perf_map import encoder_perf

    assert encoder_perf in perf_sections()
    out = encoder_perf(repeats=1)
    assert set(out) == {"clip_encoder_ms_320x240"} and float(out["clip_encoder_ms_320x240"]) > 0


def test_clue_map_query_uses_the_maps_recorded_temperature(enc: HFClipEncoder,
                                                           tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from clue.app.cli import app

    lmap = LanguageMap(make_encoder("clip", path=enc.path, temperature=0.03))
    lmap.add_frame(_frame(48, 64))
    path = lmap.save(tmp_path / "clip.map")
    res = CliRunner().invoke(app, ["map", "query", str(path), "barrel"])
    assert res.exit_code == 0, res.output
    assert "clip encoder, temperature 0.03, against object, ground, wall, floor" in res.output
    bad = CliRunner().invoke(app, ["map", "build", str(TINY), "--clip", str(tmp_path / "none"),
                                   "--out", str(tmp_path / "x.map")])
    assert bad.exit_code == 2 and "no CLIP model folder" in bad.output
    assert not (tmp_path / "x.map").exists()
