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

Several requests drawn together (``requests`` > 1: ``setitup serve`` under load) share the
calls but not the matrices: each request's rows are a matrix of their own along the batch axis
of every ``baddbmm``, of exactly the shape they have alone. A BLAS picks its kernel by a
matrix's shape (on an AMD EPYC, 3 rows alone and the same 3 rows inside 6 differ in the last
bits), so rows appended to one matrix would change the bits; matrices of one shape computed
in one batched call do not, with one thread. With several threads a BLAS may split a lone
matrix across them and not a batch of them: then a request drawn together agrees with itself
alone to float rounding only (docs/serve.md).
"""

from __future__ import annotations

import weakref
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
    """Members of one architecture with their rows padded to a common count, for
    ``requests`` requests of ``candidates`` candidates each: batch entry ``(g, s)`` of every
    product holds member g's rows of request s, as it would alone."""

    def __init__(self, members: list[Member], shapes: torch.Tensor, candidates: int,
                 times: torch.Tensor, num_objects: int, device: torch.device,
                 requests: int = 1):
        self.members, self.requests = members, requests
        config = members[0].model.config
        self.kind = config.kind
        self.k = max(m.index.shape[1] for m in members)
        self.rows = max(candidates * len(m.index) for m in members)
        g, r, k = len(members), self.rows, self.k
        self.batch = g * requests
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
        # (G, S, R, k): request s's candidates follow the s earlier requests' ones.
        offsets = torch.arange(requests) * candidates * num_objects
        self.gather = (gather[:, None] + offsets[None, :, None, None]).reshape(-1).to(device)
        self.coef = coef[:, None].to(device)  # (G, 1, R, k, 1)
        self.slots = self._per_request(slots).to(device)  # (G S, R, k)
        models = [m.model for m in members]
        with torch.no_grad():
            # Shape features per ground relation (n, k, h): the same for every candidate.
            self.feats = [m.model.shape_encoder(shapes[m.index]) for m in members]
            time_feats = torch.stack([mo.time_embedding(times) for mo in models], 1)  # (L,G,h)
        self.candidates = candidates
        if self.kind == "mlp":
            self._init_mlp(models, time_feats, device)
        else:
            self._init_transformer(models, time_feats, device)

    def _per_request(self, t: torch.Tensor, dim: int = 0) -> torch.Tensor:
        """``t`` with its member axis ``dim`` (G) repeated for every request: (G S) entries,
        member-major, as the batch axis of every product."""
        return t if self.requests == 1 else t.repeat_interleave(self.requests, dim)

    def _stacked(self, tensors: list[torch.Tensor], device: torch.device) -> torch.Tensor:
        return self._per_request(_stack(tensors, device))

    def _stacked_linear(self, layers: list[torch.nn.Linear], device) -> tuple[torch.Tensor, ...]:
        return tuple(self._per_request(t) for t in _linear(layers, device))

    def _per_row(self, per_instance: list[torch.Tensor]) -> torch.Tensor:
        """Pad per-member ``(n, ...)`` tensors, repeated for every candidate, to ``(G, R, ...)``."""
        tail = per_instance[0].shape[1:]
        out = torch.zeros(len(per_instance), self.rows, *tail, dtype=per_instance[0].dtype)
        for gi, t in enumerate(per_instance):
            out[gi, :self.candidates * len(t)] = t.repeat(self.candidates, *([1] * len(tail)))
        return out

    # -- MLP: weights folded once per model (``_folded_mlp``); the first layer's shape share
    # is constant per ground relation and its time share per level, so both are computed here.

    def _init_mlp(self, models, time_feats, device) -> None:
        folded = [_folded_mlp(mo) for mo in models]
        with torch.no_grad():
            const = [f.reshape(len(f), -1).double() @ fo["w_shape"] + fo["bias"]
                     for f, fo in zip(self.feats, folded, strict=True)]
            self.const = self._per_request(self._per_row(const).float().to(device))  # (B,R,h)
            # (L, B, 1, h): every level's time share of the first layer.
            w_time = torch.stack([fo["w_time"] for fo in folded])
            time_term = torch.einsum("lgh,gho->lgo", time_feats.double(), w_time)
            self.time_term = self._per_request(time_term[:, :, None].float().to(device), 1)
        self.w_in = self._stacked([fo["w_in"] for fo in folded], device)  # (B, k h/2, h)
        self.w_out = self._stacked([fo["w_out"] for fo in folded], device)  # (B, h, k h/2)
        self.b_out = self._stacked([fo["b_out"] for fo in folded], device)  # (B, 1, k h/2)
        self.enc1 = (self._stacked([fo["enc1"][0] for fo in folded], device),
                     self._stacked([fo["enc1"][1] for fo in folded], device))
        self.dec2 = (self._stacked([fo["dec2"][0] for fo in folded], device),
                     self._stacked([fo["dec2"][1] for fo in folded], device))
        self.hidden = [(self._stacked([fo["hidden"][i][0] for fo in folded], device),
                        self._stacked([fo["hidden"][i][1] for fo in folded], device))
                       for i in range(len(folded[0]["hidden"]))]

    def _mlp(self, poses: torch.Tensor, level: int) -> torch.Tensor:
        b, r, k = self.batch, self.rows, self.k
        w1, b1 = self.enc1
        e = F.silu(torch.baddbmm(b1, poses.reshape(b, r * k, POSE_DIM), w1), inplace=True)
        x = torch.baddbmm(self.const + self.time_term[level], e.reshape(b, r, -1), self.w_in)
        F.silu(x, inplace=True)
        for w, bias in self.hidden:
            x = F.silu(torch.baddbmm(bias, x, w), inplace=True)
        d = F.silu(torch.baddbmm(self.b_out, x, self.w_out), inplace=True)  # (B, R, k h/2)
        w2, b2 = self.dec2
        return torch.baddbmm(b2, d.reshape(b, r * k, -1), w2)  # (B, R k, 4)

    # -- transformer (pre-norm encoder layers, ReLU feed-forward, final LayerNorm) ----------

    def _init_transformer(self, models, time_feats, device) -> None:
        h, k = models[0].config.hidden, self.k
        g = len(models)
        self.heads = models[0].config.heads
        with torch.no_grad():
            padded = [torch.nn.functional.pad(f, (0, 0, 0, k - f.shape[1])) for f in self.feats]
            const = [f @ mo.token.weight[:, :h].T + mo.token.bias
                     for f, mo in zip(padded, models, strict=True)]
            const = self._per_row(const)  # (G, R, k, h)
            pos = torch.zeros(g, 1, k, h)
            for gi, mo in enumerate(models):
                if mo.position is not None:
                    pos[gi, 0] = mo.position.weight[:k]
            self.token_const = self._per_request((const + pos).to(device))  # (B, R, k, h)
            # (L, B, 1, 1, h)
            self.token_time = self._per_request(time_feats[:, :, None, None].to(device), 1)
        self.enc = [self._stacked_linear([mo.pose_encoder[0] for mo in models], device),
                    self._stacked_linear([mo.pose_encoder[2] for mo in models], device)]
        self.dec = [self._stacked_linear([mo.pose_decoder[0] for mo in models], device),
                    self._stacked_linear([mo.pose_decoder[2] for mo in models], device)]
        self.w_token = self._stacked([mo.token.weight[:, h:].T for mo in models], device)
        self.layers = []
        for i in range(len(models[0].backbone.layers)):
            ls = [mo.backbone.layers[i] for mo in models]
            self.layers.append({
                "norm1": self._stacked_norm([la.norm1 for la in ls], device),
                "norm2": self._stacked_norm([la.norm2 for la in ls], device),
                "qkv": (self._stacked([la.self_attn.in_proj_weight.T for la in ls], device),
                        self._stacked([la.self_attn.in_proj_bias[None] for la in ls], device)),
                "out": self._stacked_linear([la.self_attn.out_proj for la in ls], device),
                "ff1": self._stacked_linear([la.linear1 for la in ls], device),
                "ff2": self._stacked_linear([la.linear2 for la in ls], device),
            })
        self.norm = self._stacked_norm([mo.norm for mo in models], device)
        # Attention mask (B R, 1, 1, k): True where a key is a real object.
        self.attend = self.slots.reshape(self.batch * self.rows, 1, 1, k)

    def _stacked_norm(self, norms, device) -> tuple[torch.Tensor, torch.Tensor, float]:
        w, b, eps = _linear_norm(norms, device)
        return self._per_request(w), self._per_request(b), eps

    def _transformer(self, poses: torch.Tensor, level: int) -> torch.Tensor:
        b, r, k = self.batch, self.rows, self.k
        p = self._encode(poses)  # (B, R k, h)
        h = p.shape[-1]
        x = torch.bmm(p, self.w_token).reshape(b, r, k, h) + self.token_const
        x = (x + self.token_time[level]).reshape(b, r * k, h)
        heads, hd = self.heads, h // self.heads
        for la in self.layers:
            y = _norm(x, la["norm1"])
            qkv = torch.baddbmm(la["qkv"][1], y, la["qkv"][0])  # (B, R k, 3h)
            qkv = qkv.reshape(b * r, k, 3, heads, hd).permute(2, 0, 3, 1, 4)
            att = F.scaled_dot_product_attention(qkv[0], qkv[1], qkv[2], attn_mask=self.attend)
            att = att.transpose(1, 2).reshape(b, r * k, h)
            x = x + torch.baddbmm(la["out"][1], att, la["out"][0])
            y = _norm(x, la["norm2"])
            y = F.relu(torch.baddbmm(la["ff1"][1], y, la["ff1"][0]), inplace=True)
            x = x + torch.baddbmm(la["ff2"][1], y, la["ff2"][0])
        return self._decode(_norm(x, self.norm))

    # -- the transformers' pose encoder and decoder -----------------------------------------

    def _encode(self, poses: torch.Tensor) -> torch.Tensor:
        (w1, b1), (w2, b2) = self.enc
        p = F.silu(torch.baddbmm(b1, poses.reshape(self.batch, -1, POSE_DIM), w1),
                   inplace=True)
        return torch.baddbmm(b2, p, w2)

    def _decode(self, hidden: torch.Tensor) -> torch.Tensor:
        (w1, b1), (w2, b2) = self.dec
        d = F.silu(torch.baddbmm(b1, hidden, w1), inplace=True)
        return torch.baddbmm(b2, d, w2)  # (B, R k, 4)

    def add_to(self, eps: torch.Tensor, flat: torch.Tensor, level: int) -> None:
        """Add this bucket's weighted noise predictions for ``flat (C N, 4)`` poses into
        ``eps (C N, 4)``. Each object's terms are added in the order they are alone
        (member, then row): the gather runs member-major, then request."""
        poses = flat[self.gather]
        out = self._mlp(poses, level) if self.kind == "mlp" else self._transformer(poses, level)
        g = len(self.members)
        out = out.reshape(g, self.requests, self.rows, self.k, POSE_DIM) * self.coef
        eps.index_add_(0, self.gather, out.reshape(-1, POSE_DIM))


_FOLDED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def prepare(model: Denoiser) -> None:
    """Compute now what every stacked forward of ``model`` reuses (an MLP's folded weights),
    so that a warm server's first request on a relation does not pay it."""
    if model.config.kind == "mlp":
        _folded_mlp(model)


@torch.no_grad()
def _folded_mlp(model: Denoiser) -> dict:
    """An MLP denoiser's weights as the stacked forward uses them, computed once per model.

    Two pairs of linear maps meet with no nonlinearity between them and are folded (in
    float64): slot a's encoded pose ``p_a = e_a W_enc + b_enc`` enters the first layer as
    ``p_a W_pose[a]``, i.e. ``e_a (W_enc W_pose[a]) + b_enc W_pose[a]``; slot a's share of the
    last layer ``x W_last[a] + b_last[a]`` enters the decoder's first layer, i.e.
    ``x (W_last[a] W_dec) + (b_last[a] W_dec + b_dec)``.
    """
    if model in _FOLDED:
        return _FOLDED[model]
    d = torch.float64
    h, k = model.config.hidden, model.config.objects
    linears = [la for la in model.backbone if isinstance(la, torch.nn.Linear)]
    first, last = linears[0], linears[-1]
    w_first = first.weight.T.to(d)  # ((2k+1) h, h)
    w_pose = w_first[k * h:2 * k * h].reshape(k, h, h)
    enc_w, enc_b = model.pose_encoder[2].weight.T.to(d), model.pose_encoder[2].bias.to(d)
    dec_w, dec_b = model.pose_decoder[0].weight.T.to(d), model.pose_decoder[0].bias.to(d)
    w_last = last.weight.T.to(d).reshape(h, k, h)
    b_last = last.bias.to(d).reshape(k, h)
    out = {
        "w_shape": w_first[:k * h],
        "w_time": w_first[2 * k * h:],
        "bias": first.bias.to(d) + torch.einsum("h,kho->o", enc_b, w_pose),
        "w_in": torch.einsum("ih,kho->kio", enc_w, w_pose).reshape(-1, h).float(),
        "w_out": torch.einsum("ika,ao->iko", w_last, dec_w).reshape(h, -1).float(),
        "b_out": (b_last @ dec_w + dec_b).reshape(1, -1).float(),
        "enc1": (model.pose_encoder[0].weight.T.detach(), model.pose_encoder[0].bias[None]),
        "dec2": (model.pose_decoder[2].weight.T.detach(), model.pose_decoder[2].bias[None]),
        "hidden": [(la.weight.T.detach(), la.bias[None].detach()) for la in linears[1:-1]],
    }
    _FOLDED[model] = out
    return out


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
    """The weighted sum of ``members``' noise predictions per object, for ``requests``
    requests of ``candidates`` layouts each, of ``num_objects`` objects with encoded
    ``shapes (N, 2)``, at the network times ``times (L,)`` of the sampler's levels."""

    def __init__(self, members: list[Member], shapes: torch.Tensor, candidates: int,
                 times: torch.Tensor, device: torch.device | str = "cpu",
                 call_cost: int = CALL_COST_ROWS, requests: int = 1):
        """``requests`` > 1: several requests drawn together, each with the buckets and the
        matrices it has alone (the module docstring), so each gets the bits it gets alone."""
        device = torch.device(device)
        self.num_objects, self.candidates, self.requests = len(shapes), candidates, requests
        by_arch: dict[tuple, list[Member]] = {}
        for m in members:
            if len(m.index):
                by_arch.setdefault(_architecture(m.model), []).append(m)
        self.buckets: list[_Bucket] = []
        for group in by_arch.values():
            rows = [candidates * len(m.index) for m in group]
            for part in buckets(rows, call_cost):
                self.buckets.append(_Bucket([group[i] for i in part], shapes, candidates,
                                            times, self.num_objects, device, requests))

    @property
    def forward_passes(self) -> int:
        return len(self.buckets)

    @torch.no_grad()
    def __call__(self, x: torch.Tensor, level: int) -> torch.Tensor:
        """``x (C, N, 4)``, ``C = requests x candidates``, at level ``level`` (an index into
        ``times``) -> ``(C, N, 4)``."""
        flat = x.reshape(-1, POSE_DIM)
        eps = torch.zeros_like(flat)
        for b in self.buckets:
            b.add_to(eps, flat, level)
        return eps.reshape(x.shape)
