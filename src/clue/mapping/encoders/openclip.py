"""OpenCLIP backend: dense patch features from a CLIP ViT, weights from a local path.

``path`` is either a folder in OpenCLIP's own layout (``open_clip_config.json`` plus
``open_clip_model.safetensors``, what a Hugging Face snapshot of an OpenCLIP model
holds) or a checkpoint file together with a built-in architecture name. Nothing is
ever downloaded: the hub is switched off before OpenCLIP loads. Dense features are
the ViT's patch tokens through the final norm and projection (the plain MaskCLIP-free
recipe); queries default to the inverse of the model's logit scale as temperature
(0.01 for the released models), :meth:`OpenClipEncoder.query_defaults`.

Needs the optional extra: ``pip install 'clue[openclip]'``.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import Encoder, FeatureImage, QuerySettings
from clue.types import Frame

PICKLE_SUFFIXES = (".pt", ".pth", ".bin", ".ckpt")


def check_weights_only(path: Path) -> None:
    """Refuse weights that could run code when loaded.

    The path may come from a map file's header, i.e. from anyone who sent the map. A
    safetensors file holds only tensors; a PyTorch pickle can hold anything, so each one
    (the checkpoint, or the pickles in a folder) must load with ``weights_only=True``,
    whose unpickler refuses every global that is not a tensor type. What passes that
    check cannot execute code however OpenCLIP loads it afterwards.
    """
    files = sorted(p for p in path.iterdir() if p.suffix in PICKLE_SUFFIXES) \
        if path.is_dir() else [path]
    for f in files:
        if f.suffix == ".safetensors":
            continue
        import pickle

        import torch

        try:
            with warnings.catch_warnings():  # torch warns about protocols: noise here
                warnings.simplefilter("ignore")
                torch.load(f, map_location="cpu", weights_only=True)
        except (pickle.UnpicklingError, RuntimeError, EOFError, OSError, ValueError) as e:
            first = " ".join(str(e).split())[:160]
            raise ValueError(f"{f} is not a weights-only checkpoint, so it is not loaded "
                             f"(it could run code): {first}") from None


class OpenClipEncoder(Encoder):
    name = "openclip"

    def __init__(self, path: str | Path, model_name: str | None = None,
                 device: str = "cpu", dtype: str = "float32", batch: int = 1) -> None:
        from clue.mapping.encoders.hf_clip import DTYPES

        self.path = Path(path).expanduser()
        self.model_name = model_name
        self.device = device
        self.dtype = dtype
        self.batch = int(batch)
        if dtype not in DTYPES or self.batch < 1:
            raise ValueError(f"dtype {dtype!r} (one of {', '.join(DTYPES)}) and batch "
                             f"{batch!r} (>= 1)")
        if not self.path.exists():
            raise FileNotFoundError(
                f"no OpenCLIP weights at {self.path}: give a local folder with "
                "open_clip_config.json and weights, or a checkpoint file plus model_name "
                "(CLUE never downloads weights)")
        check_weights_only(self.path)  # before OpenCLIP sees it: it may unpickle freely
        os.environ.setdefault("HF_HUB_OFFLINE", "1")
        try:
            import open_clip
        except ImportError as e:
            raise ImportError("the 'openclip' encoder needs open_clip_torch: "
                              "pip install 'clue[openclip]'") from e
        if self.path.is_dir():
            ident = f"local-dir:{self.path}"
            model = open_clip.create_model(ident, device=device)
            self._tokenizer = open_clip.get_tokenizer(ident)
        else:
            if model_name is None:
                raise ValueError("a checkpoint file needs model_name, an OpenCLIP "
                                 "architecture such as 'ViT-B-16'")
            model = open_clip.create_model(model_name, pretrained=str(self.path), device=device)
            self._tokenizer = open_clip.get_tokenizer(model_name)
        import torch

        model.eval().to(dtype=getattr(torch, dtype))
        visual = model.visual
        if not all(hasattr(visual, a) for a in ("conv1", "proj", "ln_post", "output_tokens")):
            raise ValueError("dense features need an OpenCLIP VisionTransformer image tower, "
                             f"not {type(visual).__name__}")
        self._model = model
        size = visual.image_size
        self._size = (int(size[0]), int(size[1])) if isinstance(size, tuple | list) \
            else (int(size), int(size))
        patch = visual.conv1.stride
        self._grid = (self._size[0] // int(patch[0]), self._size[1] // int(patch[1]))
        cfg: dict[str, Any] = getattr(visual, "preprocess_cfg", {}) or {}
        self._mean = np.asarray(cfg.get("mean", open_clip.OPENAI_DATASET_MEAN), np.float32)
        self._std = np.asarray(cfg.get("std", open_clip.OPENAI_DATASET_STD), np.float32)
        self.dim = int(self.encode_text(["object"]).shape[1])

    def encode_text(self, texts: Sequence[str]) -> NDArray[np.float32]:
        import torch

        if not texts:
            return np.zeros((0, self.dim), np.float32)
        with torch.inference_mode():
            tokens = self._tokenizer(list(texts)).to(self.device)
            out = self._model.encode_text(tokens)
        return out.float().cpu().numpy()

    def encode_frame(self, frame: Frame) -> FeatureImage:
        import torch
        import torch.nn.functional as F

        x = torch.from_numpy(np.ascontiguousarray(frame.rgb)).permute(2, 0, 1)[None].float()
        x = F.interpolate(x / 255.0, size=self._size, mode="bilinear", align_corners=False,
                          antialias=True)
        mean, std = torch.from_numpy(self._mean), torch.from_numpy(self._std)
        x = (x - mean[:, None, None]) / std[:, None, None]
        visual = self._model.visual
        gh, gw = self._grid
        with torch.inference_mode():
            before = visual.output_tokens
            visual.output_tokens = True
            try:
                _, tokens = visual(x.to(self.device, getattr(torch, self.dtype)))
            finally:
                visual.output_tokens = before
            if getattr(visual, "final_ln_after_pool", False):
                tokens = visual.ln_post(tokens)  # the pooled path normed them, not the tokens
            tokens = tokens[:, -gh * gw:]  # drop any class/register tokens
            if visual.proj is not None:
                tokens = tokens @ visual.proj
        grid = tokens[0].reshape(gh, gw, -1).float().cpu().numpy()
        h, w = frame.depth.shape
        return FeatureImage.from_grid(grid, h, w)

    def query_defaults(self) -> QuerySettings:
        # The softmax then sees the logits CLIP was trained on.
        scale = getattr(self._model, "logit_scale", None)
        return QuerySettings(temperature=0.01 if scale is None
                             else 1.0 / float(scale.detach().exp()))

    def spec(self) -> dict[str, Any]:
        return {"name": self.name, "path": str(self.path), "model_name": self.model_name,
                "device": self.device, "dtype": self.dtype, "batch": self.batch}
