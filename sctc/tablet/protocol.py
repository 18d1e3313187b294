"""The live channel's client messages, validated before anything acts on them.

A tab sends JSON objects with a ``type``; everything else (not text, too long, not JSON,
unknown type or keys, wrong types, non-finite numbers) is rejected with a reason and never
reaches the control loop. Channels are clipped to [-1, 1].

======== ======================================= =====================================
type     fields                                  meaning
======== ======================================= =====================================
input    channels: [x1, x2, x3], trigger: bool   the 3-D input and the trigger
switch   (none)                                  the head switch: next device
device   device: "arm" | "wheelchair" | "tablet" choose the device directly
select   delta: -1 | 1                           move the task selection
choose   task: str (a task id)                   start that task
stop     (none)                                  end the running task
control  (none)                                  take control (when nobody has it)
resume   (none)                                  leave the hold after a disconnect
reset    (none)                                  clear a latched safety trip
======== ======================================= =====================================
"""

from __future__ import annotations

import json
import math
from typing import NamedTuple

from sctc.errors import SctcError

MAX_BYTES = 2048
DEVICES = ("arm", "wheelchair", "tablet")
_FIELDS = {
    "input": {"channels", "trigger"},
    "switch": set(),
    "device": {"device"},
    "select": {"delta"},
    "choose": {"task"},
    "stop": set(),
    "control": set(),
    "resume": set(),
    "reset": set(),
}


class Message(NamedTuple):
    type: str
    channels: tuple[float, float, float] = (0.0, 0.0, 0.0)
    trigger: bool = False
    device: str = ""
    delta: int = 0
    task: str = ""


class Rejected(NamedTuple):
    reason: str


def _number(v: object) -> float | None:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    f = float(v)
    return f if math.isfinite(f) else None


class _DuplicateKey(SctcError):
    pass


def _unique(pairs: list[tuple[str, object]]) -> dict:
    """A JSON object whose keys are all different (else the last would silently win)."""
    out: dict = {}
    for k, v in pairs:
        if k in out:
            raise _DuplicateKey(k)
        out[k] = v
    return out


def parse_message(raw: object) -> Message | Rejected:
    """Validate one frame from the live channel (``str`` or ``bytes``)."""
    if isinstance(raw, (bytes, bytearray)):
        return Rejected("binary frames are not accepted; send JSON text")
    if not isinstance(raw, str):
        return Rejected("expected a text frame")
    if len(raw.encode("utf-8", "replace")) > MAX_BYTES:
        return Rejected(f"message longer than {MAX_BYTES} bytes")
    try:
        obj = json.loads(raw, parse_constant=lambda c: float("nan"), object_pairs_hook=_unique)
    except _DuplicateKey as e:
        return Rejected(f"key {str(e)[:40]!r} appears twice; send each field once")
    except (ValueError, RecursionError):
        return Rejected("not JSON")
    if not isinstance(obj, dict):
        return Rejected("expected a JSON object")
    kind = obj.get("type")
    if not isinstance(kind, str) or kind not in _FIELDS:
        return Rejected(f"unknown message type {str(kind)[:40]!r}; use one of {sorted(_FIELDS)}")
    extra = set(obj) - _FIELDS[kind] - {"type"}
    if extra:
        return Rejected(f"unknown fields {sorted(str(k)[:40] for k in extra)} for {kind!r}")
    if kind == "input":
        ch = obj.get("channels")
        if not isinstance(ch, list) or len(ch) != 3:
            return Rejected("input.channels must be a list of 3 numbers")
        vals = [_number(c) for c in ch]
        if any(v is None for v in vals):
            return Rejected("input.channels must be finite numbers")
        trig = obj.get("trigger", False)
        if not isinstance(trig, bool):
            return Rejected("input.trigger must be true or false")
        clipped = tuple(min(1.0, max(-1.0, v)) for v in vals)  # type: ignore[type-var]
        return Message("input", channels=clipped, trigger=trig)  # type: ignore[arg-type]
    if kind == "device":
        dev = obj.get("device")
        if dev not in DEVICES:
            return Rejected(f"device must be one of {list(DEVICES)}")
        return Message("device", device=dev)
    if kind == "select":
        d = obj.get("delta")
        if isinstance(d, bool) or d not in (-1, 1):
            return Rejected("select.delta must be -1 or 1")
        return Message("select", delta=int(d))
    if kind == "choose":
        task = obj.get("task")
        if not isinstance(task, str) or not 0 < len(task) <= 200:
            return Rejected("choose.task must be a task id (a string)")
        return Message("choose", task=task)
    return Message(kind)
