"""Where the networks run: ``cpu`` (the default), ``cuda`` (``cuda:N``) or ``mps``.

Only torch's own device handling is used: tensors are created on, or moved to, the device; no
code path exists for one device alone, so the CPU tests cover the same code a GPU runs. Noise is
always drawn on the CPU generator (see the sampler), so a seed means the same thing everywhere.
"""

from __future__ import annotations

import torch

from setitup.errors import SetItUpError

CHOICES = ("cpu", "cuda", "mps")


class DeviceError(SetItUpError):
    """A device that is not valid or not available on this machine."""


def resolve(name: str | torch.device | None) -> torch.device:
    """``name`` as a ``torch.device``, checked to exist here; ``DeviceError`` otherwise."""
    if isinstance(name, torch.device):
        return name
    text = (name or "cpu").strip().lower()
    kind = text.split(":", 1)[0]
    if kind not in CHOICES:
        raise DeviceError(f"unknown device {name!r}; choose one of {', '.join(CHOICES)} "
                          "(cuda:N for a particular GPU)")
    try:
        device = torch.device(text)
    except RuntimeError as exc:
        raise DeviceError(f"invalid device {name!r}: {exc}") from None
    if kind == "cuda":
        if not torch.cuda.is_available():
            raise DeviceError("device 'cuda' was asked for, but torch sees no CUDA GPU here "
                              f"(torch {torch.__version__}, built "
                              f"{'with' if torch.version.cuda else 'without'} CUDA); "
                              "use --device cpu")
        if device.index is not None and device.index >= torch.cuda.device_count():
            raise DeviceError(f"device {text!r}: only {torch.cuda.device_count()} CUDA "
                              "device(s) here")
    if kind == "mps" and not (hasattr(torch.backends, "mps")
                              and torch.backends.mps.is_available()):
        raise DeviceError("device 'mps' was asked for, but this machine has no usable Apple "
                          "Metal GPU; use --device cpu")
    return device
