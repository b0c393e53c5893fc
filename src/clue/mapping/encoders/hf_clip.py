"""CLIP and SigLIP on ``transformers``: dense features for real images without torchvision.

OpenCLIP imports torchvision, and no torchvision wheel loads beside the pinned CPU
torch; ``transformers``' CLIP and SigLIP models are plain torch. ``path`` is a local folder as
``save_pretrained`` writes it (``config.json``, weights, tokenizer files, and
``preprocessor_config.json`` for the image mean and std); it is read with
``local_files_only``, so nothing is ever downloaded.

Dense features follow MaskCLIP (Zhou et al., ECCV 2022): a CLIP's patch tokens are not
aligned with text, because its last block mixes every token with the class token, but
the last block's *value* embeddings of each patch, through the attention's output
projection, the final layernorm and the visual projection, are (the query-key mixing,
the residual and the MLP of that block are skipped). SigLIP pools not in its last block
but in an attention-pooling head (a learnt probe attends to the patches); the same
idea is applied there: every patch token goes through the head's value and output
projections, then the head's residual MLP, as if the probe attended to it alone. The
patch grid is upsampled bilinearly and unit-normalised.

The frame is resized (aspect kept: the short side to the model's image size, the long
side to whole patches, with interpolated position embeddings) and normalised here,
with torch, so no image processor (PIL, torchvision) is involved.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import DEFAULT_BACKGROUND, Encoder, FeatureImage, QuerySettings
from clue.types import Frame

# Image statistics for a folder without preprocessor_config.json: OpenAI's for CLIP
# (every released CLIP checkpoint but a few uses them), 0.5 for SigLIP (all of Google's).
_CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
_CLIP_STD = (0.26862954, 0.26130258, 0.27577711)
_STATS = {"clip": (_CLIP_MEAN, _CLIP_STD), "siglip": ((0.5,) * 3, (0.5,) * 3)}
DTYPES = ("float32", "float16", "bfloat16")


class HFClipEncoder(Encoder):
    """MaskCLIP dense features of a ``transformers`` CLIP or SigLIP model in a local
    folder (``model_type`` "clip" or "siglip" in its ``config.json``).

    ``temperature`` for queries defaults to the inverse of the model's learnt logit
    scale (0.01 for the released CLIPs, whose scale is 100): the softmax then sees the
    logits CLIP was trained on. ``cell`` is the size in px of one feature of the
    upsampled grid (1: one per pixel, as the frame; larger: fewer table rows).
    ``device`` (``cpu``, ``cuda``, ``cuda:1``, ...) and ``dtype`` (``float32``,
    ``float16``, ``bfloat16``) are where and in what precision the model runs; ``batch``
    frames go through it at once (:meth:`encode_frames`).
    """

    name = "clip"

    def __init__(self, path: str | Path, device: str = "cpu", temperature: float | None = None,
                 background: Sequence[str] | None = None, cell: int = 1,
                 dtype: str = "float32", batch: int = 1) -> None:
        self.path = Path(path).expanduser()
        self.device = device
        self.cell = int(cell)
        self.batch = int(batch)
        self.dtype = dtype
        if self.cell < 1 or self.batch < 1:
            raise ValueError("cell and batch must be >= 1")
        if dtype not in DTYPES:
            raise ValueError(f"dtype {dtype!r}: one of {', '.join(DTYPES)}")
        if not (self.path / "config.json").is_file():
            raise FileNotFoundError(
                f"no CLIP model folder at {self.path} (needs config.json, weights and "
                "tokenizer files, as save_pretrained writes them; CLUE never downloads weights)")
        os.environ.setdefault("HF_HUB_OFFLINE", "1")  # belt and braces to local_files_only
        import torch
        from transformers import AutoTokenizer, CLIPModel, SiglipModel
        from transformers.utils import logging as hf_logging

        hf_logging.disable_progress_bar()  # a "Loading weights" bar per process is noise
        kind = json.loads((self.path / "config.json").read_text()).get("model_type")
        if kind not in _STATS:
            raise ValueError(f"{self.path} holds a {kind!r} model; the 'clip' encoder "
                             "reads CLIP and SigLIP models (model_type 'clip' or 'siglip')")
        self.kind = str(kind)
        model_cls = CLIPModel if kind == "clip" else SiglipModel
        try:
            self._model = model_cls.from_pretrained(str(self.path), local_files_only=True)
            self._tokenizer = AutoTokenizer.from_pretrained(str(self.path),
                                                            local_files_only=True)
        except OSError as e:
            raise FileNotFoundError(f"cannot load the CLIP model in {self.path}: {e}") from None
        try:
            self._model.eval().to(device=device, dtype=getattr(torch, dtype))
        except (RuntimeError, AssertionError, ValueError) as e:  # no such device here
            raise ValueError(f"cannot run the CLIP model on device {device!r}: "
                             f"{' '.join(str(e).split())[:200]}") from None
        self._torch_dtype = getattr(torch, dtype)
        cfg: Any = self._model.config  # typed as optional sub-configs; loaded, they are set
        self._image_size = int(cfg.vision_config.image_size)
        self._patch = int(cfg.vision_config.patch_size)
        self._max_tokens = int(cfg.text_config.max_position_embeddings)
        pre = self.path / "preprocessor_config.json"
        stats = json.loads(pre.read_text()) if pre.is_file() else {}
        mean, std = _STATS[self.kind]
        self._mean = torch.tensor(stats.get("image_mean", mean), dtype=torch.float32)
        self._std = torch.tensor(stats.get("image_std", std), dtype=torch.float32)
        self.temperature = temperature
        self._temperature = float(temperature) if temperature is not None \
            else 1.0 / float(self._model.logit_scale.detach().exp())
        self.background = tuple(background) if background is not None else None
        self.dim = int(self.encode_text(["object"]).shape[1])

    # ------------------------------------------------------------------ text
    def encode_text(self, texts: Sequence[str]) -> NDArray[np.float32]:
        import torch

        if not texts:
            return np.zeros((0, self.dim), np.float32)
        siglip = self.kind == "siglip"
        # SigLIP pools its last token and was trained on texts padded to full length
        # without an attention mask; CLIP pools the end-of-text token, masked padding.
        tok = self._tokenizer(list(texts), padding="max_length" if siglip else True,
                              truncation=True, max_length=self._max_tokens, return_tensors="pt")
        mask = None if siglip else tok["attention_mask"].to(self.device)
        with torch.inference_mode():
            out = self._model.get_text_features(input_ids=tok["input_ids"].to(self.device),
                                                attention_mask=mask)
            # transformers 5 returns the model output, 4.x the projected tensor
            emb = out if isinstance(out, torch.Tensor) else out.pooler_output
            emb = torch.nn.functional.normalize(emb.float(), dim=-1)
        return emb.cpu().numpy()

    # ------------------------------------------------------------------ frames
    def input_size(self, height: int, width: int) -> tuple[int, int]:
        """The network's input size for a ``height x width`` frame: the short side at
        the model's image size, the long side scaled alike to whole patches."""
        s, p = self._image_size, self._patch
        scale = s / min(height, width)
        return (max(p, round(height * scale / p) * p), max(p, round(width * scale / p) * p))

    def encode_frame(self, frame: Frame) -> FeatureImage:
        return self.encode_frames([frame])[0]

    def encode_frames(self, frames: Sequence[Frame]) -> list[FeatureImage]:
        """Frames of one size go through the model together, ``batch`` at a time."""
        out: list[FeatureImage] = []
        for i in range(0, len(frames), self.batch):
            part = list(frames[i:i + self.batch])
            sizes = {f.rgb.shape[:2] for f in part}
            if len(sizes) > 1:  # frames of other sizes: one at a time
                for f in part:
                    out += self._encode([f])
            else:
                out += self._encode(part)
        return out

    def _encode(self, frames: list[Frame]) -> list[FeatureImage]:
        import torch
        import torch.nn.functional as F

        h, w = frames[0].rgb.shape[:2]
        ih, iw = self.input_size(h, w)
        # a copy: frames decoded from a recording can be read-only, which torch rejects
        x = torch.from_numpy(np.stack([np.array(f.rgb, np.uint8) for f in frames])
                             ).permute(0, 3, 1, 2).float()
        # antialias: a plain bilinear downscale of a 640 px frame to 224 px aliases
        x = F.interpolate(x / 255.0, size=(ih, iw), mode="bilinear", align_corners=False,
                          antialias=True)
        x = (x - self._mean[:, None, None]) / self._std[:, None, None]
        gh, gw = -(-h // self.cell), -(-w // self.cell)
        with torch.inference_mode():
            grid = self._dense(x.to(self.device, self._torch_dtype), ih // self._patch,
                               iw // self._patch)
            up = F.interpolate(grid.float(), size=(gh, gw), mode="bilinear",
                               align_corners=False)
            up = F.normalize(up.permute(0, 2, 3, 1), dim=-1)  # (n, gh, gw, dim)
        tables = up.cpu().numpy()
        out = []
        for table in tables:
            if self.cell == 1:  # one row per pixel, in raster order
                index = np.arange(h * w, dtype=np.int32).reshape(h, w)
                out.append(FeatureImage(table.reshape(h * w, self.dim), index))
            else:
                out.append(FeatureImage.from_grid(table, h, w))
        return out

    def _dense(self, x: Any, gh: int, gw: int) -> Any:
        """MaskCLIP patch features, ``(n, dim, gh, gw)``, of ``n`` normalised images."""
        model: Any = self._model  # CLIP or SigLIP: their submodules are told apart by kind
        vm = model.vision_model
        if self.kind == "siglip":
            import torch.nn.functional as F

            hidden = vm.post_layernorm(vm.encoder(
                inputs_embeds=vm.embeddings(x, interpolate_pos_encoding=True)).last_hidden_state)
            head = vm.head
            e = hidden.shape[-1]
            attn = head.attention  # nn.MultiheadAttention: q, k, v stacked in in_proj
            v = F.linear(hidden, attn.in_proj_weight[2 * e:], attn.in_proj_bias[2 * e:])
            a = attn.out_proj(v)
            tokens = a + head.mlp(head.layernorm(a))  # no class token in SigLIP
            return tokens.reshape(len(x), gh, gw, -1).permute(0, 3, 1, 2)
        hidden = vm.pre_layrnorm(vm.embeddings(x, interpolate_pos_encoding=True))
        layers = vm.encoder.layers
        for layer in layers[:-1]:
            out = layer(hidden, attention_mask=None)
            hidden = out[0] if isinstance(out, tuple) else out  # 4.x returns a tuple
        last = layers[-1]
        v = last.self_attn.out_proj(last.self_attn.v_proj(last.layer_norm1(hidden)))
        tokens = model.visual_projection(vm.post_layernorm(v[:, 1:]))  # no class token
        return tokens.reshape(len(x), gh, gw, -1).permute(0, 3, 1, 2)

    # ------------------------------------------------------------------ settings
    def query_defaults(self) -> QuerySettings:
        return QuerySettings(self._temperature, self.background or DEFAULT_BACKGROUND)

    def spec(self) -> dict[str, Any]:
        return {"name": self.name, "path": str(self.path), "device": self.device,
                "temperature": self.temperature,
                "background": None if self.background is None else list(self.background),
                "cell": self.cell, "dtype": self.dtype, "batch": self.batch}


def tiny_clip(path: str | Path, seed: int = 0, image_size: int = 32, patch: int = 8,
              dim: int = 16, layers: int = 2, kind: str = "clip") -> Path:
    """Write a tiny randomly initialised CLIP (or ``kind="siglip"``: SigLIP) with its
    tokenizer and image statistics to ``path``: what the tests and ``clue bench perf``
    run the encoder on without weights.

    Its tokenizer knows the byte-level alphabet only (no merges), which tokenises any
    text; the model is a ``layers``-block ViT and a 1-block text tower.
    """
    import torch
    from tokenizers import pre_tokenizers
    from transformers import CLIPConfig, CLIPModel, CLIPTokenizer, SiglipConfig, SiglipModel
    from transformers.utils import logging as hf_logging

    hf_logging.disable_progress_bar()

    if kind not in _STATS:
        raise ValueError(f"kind is 'clip' or 'siglip', not {kind!r}")
    path = Path(path)
    chars = sorted(pre_tokenizers.ByteLevel.alphabet())
    vocab = {"<|startoftext|>": 0, "<|endoftext|>": 1}
    for c in [*chars, *(c + "</w>" for c in chars)]:
        vocab.setdefault(c, len(vocab))
    CLIPTokenizer(vocab=vocab, merges=[]).save_pretrained(str(path))
    width = 2 * dim if kind == "clip" else dim  # SigLIP has no projection: width is dim
    common = {"hidden_size": width, "intermediate_size": 2 * width, "num_attention_heads": 2}
    text = {**common, "num_hidden_layers": 1, "vocab_size": len(vocab),
            "max_position_embeddings": 32, "bos_token_id": 0, "eos_token_id": 1,
            "pad_token_id": 1}
    vision = {**common, "num_hidden_layers": layers, "image_size": image_size,
              "patch_size": patch}
    torch.manual_seed(seed)
    if kind == "clip":
        CLIPModel(CLIPConfig(text_config=text, vision_config=vision, projection_dim=dim)
                  ).save_pretrained(str(path))
    else:
        SiglipModel(SiglipConfig(text_config=text, vision_config=vision)
                    ).save_pretrained(str(path))
    mean, std = _STATS[kind]
    stats = {"image_mean": list(mean), "image_std": list(std)}
    (path / "preprocessor_config.json").write_text(json.dumps(stats))
    return path


__all__ = ["HFClipEncoder", "tiny_clip"]
