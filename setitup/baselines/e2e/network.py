"""A language-conditioned pose denoiser over object tokens (StructDiffusion-style).

As the paper's appendix describes: each object is one token combining its shape and pose
embeddings (the same two-layer encoders as the relation denoisers), and the sentence embedding
of the instruction and the time embedding enter as tokens of their own; a transformer encoder
(4 residual attention layers, 2 heads, layer norms before and after) mixes them and a pose
decoder reads the noise off the object tokens.

One deliberate addition: a token also carries the sentence embedding of the object's name. A 2D
bounding box cannot tell a fork from a knife (StructDiffusion's point clouds can), and without
names the model could not follow an instruction about particular objects at all. There is no
position embedding, so the network does not depend on the order the objects are listed in.
"""

from __future__ import annotations

import torch
from pydantic import BaseModel, Field
from torch import nn

from setitup.diffusion.encoding import POSE_DIM, SHAPE_DIM
from setitup.diffusion.networks import TimeEmbedding, encoder


class E2EConfig(BaseModel):
    """Everything needed to rebuild the network; stored in the weights' metadata."""

    objects: int = Field(default=16, ge=1, description="most objects per scene")
    text_dim: int = Field(default=384, ge=1, description="sentence embedding size")
    hidden: int = Field(default=128, ge=8)
    layers: int = Field(default=4, ge=1)
    heads: int = Field(default=2, ge=1)


class LanguageConditionedDenoiser(nn.Module):
    """Predicts the noise on ``poses (B, K, 4)`` from ``shapes (B, K, 2)``, object-name
    embeddings ``names (B, K, E)``, the instruction embedding ``text (B, E)``, ``t (B,)`` in
    [0, 1) and ``mask (B, K)`` (True for real objects)."""

    def __init__(self, config: E2EConfig):
        super().__init__()
        self.config = config
        h = config.hidden
        self.shape_encoder = encoder(SHAPE_DIM, h)
        self.pose_encoder = encoder(POSE_DIM, h)
        self.name_encoder = nn.Linear(config.text_dim, h)
        self.text_encoder = encoder(config.text_dim, h)
        self.time_embedding = TimeEmbedding(h, 1)
        self.token = nn.Linear(3 * h, h)
        self.type_embedding = nn.Embedding(3, h)  # 0 instruction, 1 time, 2 object
        self.norm_in = nn.LayerNorm(h)
        layer = nn.TransformerEncoderLayer(h, config.heads, 2 * h, dropout=0.0,
                                           batch_first=True, norm_first=True)
        self.backbone = nn.TransformerEncoder(layer, config.layers, enable_nested_tensor=False)
        self.norm_out = nn.LayerNorm(h)
        self.pose_decoder = nn.Sequential(nn.Linear(h, h // 2), nn.SiLU(),
                                          nn.Linear(h // 2, POSE_DIM))

    def forward(self, poses: torch.Tensor, shapes: torch.Tensor, names: torch.Tensor,
                text: torch.Tensor, t: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        b, k = poses.shape[:2]
        if k > self.config.objects:
            raise ValueError(f"the end-to-end model takes at most {self.config.objects} "
                             f"objects, got {k}")
        objects = self.token(torch.cat([self.shape_encoder(shapes), self.pose_encoder(poses),
                                        self.name_encoder(names)], -1))
        types = self.type_embedding.weight
        tokens = torch.cat([(self.text_encoder(text) + types[0])[:, None],
                            (self.time_embedding(t) + types[1])[:, None],
                            objects + types[2]], 1)
        pad = torch.cat([torch.zeros(b, 2, dtype=torch.bool), ~mask], 1)
        hidden = self.norm_out(self.backbone(self.norm_in(tokens), src_key_padding_mask=pad))
        return self.pose_decoder(hidden[:, 2:]) * mask[..., None]
