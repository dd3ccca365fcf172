"""Every relation type's denoiser of a graph as a few batched forward passes.

Why: the composed sampler evaluates all relation types of a graph at every step, each on a
handful of rows (ground relations x candidates). Run one module at a time, those small forwards
cost more in call overhead than in arithmetic. Denoisers of one architecture (the MLPs of one
arity, the transformers of one width) have weight matrices of the same shapes, so their weights
are stacked along a leading axis and one ``torch.baddbmm`` runs a layer for all of them.

Rows are padded to a common count within a stack. Relation types with very different row
counts (one ground relation vs forty) would waste most of a single stack on padding, so each
architecture's relation types are split into *buckets* of similar row counts, chosen to minimise
padded rows plus a per-bucket call cost (a small dynamic programme). Everything that does not
change while sampling (the shapes' share of the first layer, every level's time features, the
gather and scatter indices) is computed once here.

The result equals the sum of each denoiser's own ``forward`` up to float rounding
(``tests/diffusion/test_stacked.py`` checks it against ``Denoiser.forward``).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from setitup.diffusion.encoding import POSE_DIM
from setitup.diffusion.networks import Denoiser

#: A bucket costs one call per layer; in rows of arithmetic that is about this many.
CALL_COST_ROWS = 32


@dataclass
class Member:
    """One relation type's ground relations: ``index (n, k)`` object indices, ``mask (n, k)``
    real arguments, ``weight`` its factor weight in the sum."""

    model: Denoiser
    index: torch.Tensor
    mask: torch.Tensor
    weight: float = 1.0


def buckets(rows: list[int], call_cost: int = CALL_COST_ROWS) -> list[list[int]]:
    """Split items (by their row counts) into groups padded to their largest member, minimising
    total padded rows plus ``call_cost`` per group. Returns indices into ``rows``."""
    order = sorted(range(len(rows)), key=lambda i: rows[i])
    r = [rows[i] for i in order]
    best = [0.0] + [float("inf")] * len(r)
    cut = [0] * (len(r) + 1)
    for j in range(1, len(r) + 1):
        for i in range(j):
            cost = best[i] + (j - i) * r[j - 1] + call_cost
            if cost < best[j]:
                best[j], cut[j] = cost, i
    groups, j = [], len(r)
    while j > 0:
        groups.append([order[i] for i in range(cut[j], j)])
        j = cut[j]
    return groups[::-1]


def _stack(tensors: list[torch.Tensor], device: torch.device) -> torch.Tensor:
    return torch.stack([t.detach() for t in tensors]).to(device)


def _linear(layers: list[torch.nn.Linear], device) -> tuple[torch.Tensor, torch.Tensor]:
    """Stacked ``(G, in, out)`` weights and ``(G, 1, out)`` biases of equally shaped layers."""
    return (_stack([la.weight.T for la in layers], device),
            _stack([la.bias[None] for la in layers], device))


class _Bucket:
    """Members of one architecture with their rows padded to a common count."""

    def __init__(self, members: list[Member], shapes: torch.Tensor, candidates: int,
                 times: torch.Tensor, num_objects: int, device: torch.device):
        self.members = members
        config = members[0].model.config
        self.kind = config.kind
        self.k = max(m.index.shape[1] for m in members)
        self.rows = max(candidates * len(m.index) for m in members)
        g, r, k = len(members), self.rows, self.k
        # Row j of a member is candidate j // n, ground relation j % n (candidate-major).
        gather = torch.zeros(g, r, k, dtype=torch.long)
        coef = torch.zeros(g, r, k, 1)
        slots = torch.zeros(g, r, k, dtype=torch.bool)
        slots[:, :, 0] = True  # padding rows attend to one slot, so attention stays finite
        for gi, m in enumerate(members):
            n, km = m.index.shape
            cand = torch.arange(candidates).repeat_interleave(n)
            idx = m.index.repeat(candidates, 1)
            mask = m.mask.repeat(candidates, 1)
            gather[gi, :len(idx), :km] = cand[:, None] * num_objects + idx
            coef[gi, :len(idx), :km, 0] = m.weight * mask.float()
            slots[gi, :len(idx), :km] = mask
        self.gather = gather.reshape(-1).to(device)
        self.coef = coef.to(device)
        self.slots = slots.to(device)
        models = [m.model for m in members]
        with torch.no_grad():
            # Shape features per padded row: (G, R, k, h), constant while sampling.
            feats = torch.zeros(g, r, k, config.hidden)
            for gi, m in enumerate(members):
                n, km = m.index.shape
                f = m.model.shape_encoder(shapes[m.index])  # (n, km, h)
                feats[gi, :candidates * n, :km] = f.repeat(candidates, 1, 1)
            time_feats = torch.stack([mo.time_embedding(times) for mo in models], 1)  # (L,G,h)
        if self.kind == "mlp":
            self._init_mlp(models, feats, time_feats, device)
        else:
            self._init_transformer(models, feats, time_feats, device)

    # -- MLP ---------------------------------------------------------------------------------
    # Two pairs of linear maps meet with no nonlinearity between them, so each pair is folded
    # into one matrix (in float64, then float32): the pose encoder's second layer with the
    # pose share of the backbone's first layer, and the backbone's last layer with the pose
    # decoder's first. That cuts the arithmetic per row by about 40%; the first layer's shape
    # and time shares are constant per row and per level and are computed here once.

    def _init_mlp(self, models, feats, time_feats, device) -> None:
        h, k = models[0].config.hidden, self.k
        g, r = feats.shape[:2]
        d = torch.float64
        firsts = [mo.backbone[0] for mo in models]
        linears = [[la for la in mo.backbone if isinstance(la, torch.nn.Linear)]
                   for mo in models]
        with torch.no_grad():
            w_first = torch.stack([f.weight.T for f in firsts]).to(d)  # (G, (2k+1) h, h)
            w_shape, w_pose = w_first[:, :k * h], w_first[:, k * h:2 * k * h]
            w_time = w_first[:, 2 * k * h:]
            bias = torch.stack([f.bias for f in firsts]).to(d)[:, None]  # (G, 1, h)
            enc_w = torch.stack([mo.pose_encoder[2].weight.T for mo in models]).to(d)
            enc_b = torch.stack([mo.pose_encoder[2].bias for mo in models]).to(d)
            # Slot a's encoded pose p_a = e_a W_enc + b_enc enters the first layer as
            # p_a W_pose[a]: folded, e_a (W_enc W_pose[a]) + b_enc W_pose[a].
            w_pose = w_pose.reshape(g, k, h, h)
            self.w_in = torch.einsum("gih,gkho->gkio", enc_w, w_pose).reshape(g, -1, h)
            enc_bias = torch.einsum("gh,gkho->go", enc_b, w_pose)[:, None]
            const = torch.bmm(feats.reshape(g, r, k * h).to(d), w_shape) + bias + enc_bias
            self.const = const.float().to(device)  # (G, R, h)
            self.w_in = self.w_in.float().to(device)  # (G, k h/2, h)
            # (L, G, 1, h): every level's time share of the first layer.
            self.time_term = torch.einsum("lgh,gho->lgo", time_feats.to(d), w_time)[:, :, None]
            self.time_term = self.time_term.float().to(device)
            # Slot a's hidden state x W_last[a] + b_last[a] enters the decoder's first layer:
            # folded, x (W_last[a] W_dec) + (b_last[a] W_dec + b_dec).
            w_last = torch.stack([ls[-1].weight.T for ls in linears]).to(d).reshape(g, h, k, h)
            b_last = torch.stack([ls[-1].bias for ls in linears]).to(d).reshape(g, k, h)
            dec_w = torch.stack([mo.pose_decoder[0].weight.T for mo in models]).to(d)
            dec_b = torch.stack([mo.pose_decoder[0].bias for mo in models]).to(d)
            self.w_out = torch.einsum("gika,gao->giko", w_last, dec_w).reshape(g, h, -1)
            self.b_out = (torch.einsum("gka,gao->gko", b_last, dec_w) + dec_b[:, None])
            self.w_out = self.w_out.float().to(device)  # (G, h, k h/2)
            self.b_out = self.b_out.reshape(g, 1, -1).float().to(device)
        self.enc1 = _linear([mo.pose_encoder[0] for mo in models], device)
        self.dec2 = _linear([mo.pose_decoder[2] for mo in models], device)
        self.hidden = [_linear([ls[i] for ls in linears], device)
                       for i in range(1, len(linears[0]) - 1)]

    def _mlp(self, poses: torch.Tensor, level: int) -> torch.Tensor:
        g, r, k = self.coef.shape[:3]
        w1, b1 = self.enc1
        e = F.silu(torch.baddbmm(b1, poses.reshape(g, r * k, POSE_DIM), w1), inplace=True)
        x = torch.baddbmm(self.const + self.time_term[level], e.reshape(g, r, -1), self.w_in)
        F.silu(x, inplace=True)
        for w, b in self.hidden:
            x = F.silu(torch.baddbmm(b, x, w), inplace=True)
        d = F.silu(torch.baddbmm(self.b_out, x, self.w_out), inplace=True)  # (G, R, k h/2)
        w2, b2 = self.dec2
        return torch.baddbmm(b2, d.reshape(g, r * k, -1), w2)  # (G, R k, 4)

    # -- transformer (pre-norm encoder layers, ReLU feed-forward, final LayerNorm) ----------

    def _init_transformer(self, models, feats, time_feats, device) -> None:
        h, k = models[0].config.hidden, self.k
        g, r = feats.shape[:2]
        self.heads = models[0].config.heads
        with torch.no_grad():
            w_shape = torch.stack([mo.token.weight[:, :h].T for mo in models])  # (G, h, h)
            bias = torch.stack([mo.token.bias for mo in models])[:, None, None]
            const = torch.einsum("grkh,gho->grko", feats, w_shape) + bias
            pos = torch.zeros(g, 1, k, h)
            for gi, mo in enumerate(models):
                if mo.position is not None:
                    pos[gi, 0] = mo.position.weight[:k]
            self.token_const = (const + pos).to(device)  # (G, R, k, h)
            self.token_time = time_feats[:, :, None, None].to(device)  # (L, G, 1, 1, h)
        self.enc = [_linear([mo.pose_encoder[0] for mo in models], device),
                    _linear([mo.pose_encoder[2] for mo in models], device)]
        self.dec = [_linear([mo.pose_decoder[0] for mo in models], device),
                    _linear([mo.pose_decoder[2] for mo in models], device)]
        self.w_token = _stack([mo.token.weight[:, h:].T for mo in models], device)
        self.layers = []
        for i in range(len(models[0].backbone.layers)):
            ls = [mo.backbone.layers[i] for mo in models]
            self.layers.append({
                "norm1": _linear_norm([la.norm1 for la in ls], device),
                "norm2": _linear_norm([la.norm2 for la in ls], device),
                "qkv": (_stack([la.self_attn.in_proj_weight.T for la in ls], device),
                        _stack([la.self_attn.in_proj_bias[None] for la in ls], device)),
                "out": _linear([la.self_attn.out_proj for la in ls], device),
                "ff1": _linear([la.linear1 for la in ls], device),
                "ff2": _linear([la.linear2 for la in ls], device),
            })
        self.norm = _linear_norm([mo.norm for mo in models], device)
        # Attention mask (G R, 1, 1, k): True where a key is a real object.
        self.attend = self.slots.reshape(g * r, 1, 1, k)

    def _transformer(self, poses: torch.Tensor, level: int) -> torch.Tensor:
        g, r, k = self.coef.shape[:3]
        p = self._encode(poses)  # (G, R k, h)
        h = p.shape[-1]
        x = torch.bmm(p, self.w_token).reshape(g, r, k, h) + self.token_const
        x = (x + self.token_time[level]).reshape(g, r * k, h)
        heads, hd = self.heads, h // self.heads
        for la in self.layers:
            y = _norm(x, la["norm1"])
            qkv = torch.baddbmm(la["qkv"][1], y, la["qkv"][0])  # (G, R k, 3h)
            qkv = qkv.reshape(g * r, k, 3, heads, hd).permute(2, 0, 3, 1, 4)
            att = F.scaled_dot_product_attention(qkv[0], qkv[1], qkv[2], attn_mask=self.attend)
            att = att.transpose(1, 2).reshape(g, r * k, h)
            x = x + torch.baddbmm(la["out"][1], att, la["out"][0])
            y = _norm(x, la["norm2"])
            y = F.relu(torch.baddbmm(la["ff1"][1], y, la["ff1"][0]), inplace=True)
            x = x + torch.baddbmm(la["ff2"][1], y, la["ff2"][0])
        return self._decode(_norm(x, self.norm))

    # -- the transformers' pose encoder and decoder -----------------------------------------

    def _encode(self, poses: torch.Tensor) -> torch.Tensor:
        (w1, b1), (w2, b2) = self.enc
        g = len(w1)
        p = F.silu(torch.baddbmm(b1, poses.reshape(g, -1, POSE_DIM), w1), inplace=True)
        return torch.baddbmm(b2, p, w2)

    def _decode(self, hidden: torch.Tensor) -> torch.Tensor:
        (w1, b1), (w2, b2) = self.dec
        d = F.silu(torch.baddbmm(b1, hidden, w1), inplace=True)
        return torch.baddbmm(b2, d, w2)  # (G, R k, 4)

    def add_to(self, eps: torch.Tensor, flat: torch.Tensor, level: int) -> None:
        """Add this bucket's weighted noise predictions for ``flat (C N, 4)`` poses into
        ``eps (C N, 4)``."""
        poses = flat[self.gather]
        out = self._mlp(poses, level) if self.kind == "mlp" else self._transformer(poses, level)
        out = out.reshape(*self.coef.shape[:3], POSE_DIM) * self.coef
        eps.index_add_(0, self.gather, out.reshape(-1, POSE_DIM))


def _linear_norm(norms, device) -> tuple[torch.Tensor, torch.Tensor, float]:
    return (_stack([n.weight[None] for n in norms], device),
            _stack([n.bias[None] for n in norms], device), float(norms[0].eps))


def _norm(x: torch.Tensor, params: tuple[torch.Tensor, torch.Tensor, float]) -> torch.Tensor:
    w, b, eps = params
    return F.layer_norm(x, x.shape[-1:], eps=eps) * w + b


def _architecture(model: Denoiser) -> tuple:
    c = model.config
    return (c.kind, c.objects if c.kind == "mlp" else 0, c.hidden, c.layers, c.heads,
            c.time_width)


class StackedDenoisers:
    """The weighted sum of ``members``' noise predictions per object, for ``candidates``
    layouts of ``num_objects`` objects with encoded ``shapes (N, 2)``, at the network times
    ``times (L,)`` of the sampler's levels."""

    def __init__(self, members: list[Member], shapes: torch.Tensor, candidates: int,
                 times: torch.Tensor, device: torch.device | str = "cpu",
                 call_cost: int = CALL_COST_ROWS):
        device = torch.device(device)
        self.num_objects, self.candidates = len(shapes), candidates
        by_arch: dict[tuple, list[Member]] = {}
        for m in members:
            if len(m.index):
                by_arch.setdefault(_architecture(m.model), []).append(m)
        self.buckets: list[_Bucket] = []
        for group in by_arch.values():
            rows = [candidates * len(m.index) for m in group]
            for part in buckets(rows, call_cost):
                self.buckets.append(_Bucket([group[i] for i in part], shapes, candidates,
                                            times, self.num_objects, device))

    @property
    def forward_passes(self) -> int:
        return len(self.buckets)

    @torch.no_grad()
    def __call__(self, x: torch.Tensor, level: int) -> torch.Tensor:
        """``x (C, N, 4)`` at level ``level`` (an index into ``times``) -> ``(C, N, 4)``."""
        flat = x.reshape(-1, POSE_DIM)
        eps = torch.zeros_like(flat)
        for b in self.buckets:
            b.add_to(eps, flat, level)
        return eps.reshape(x.shape)
