"""What a base scene's MJCF holds, read without compiling it: its bodies (names a built
object may not take) and the objects it lets a world place."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

from sctc.paths import scene_path


@lru_cache(maxsize=16)
def scene_bodies(scene: str) -> frozenset[str]:
    """Every body name of scene ``scene``'s MJCF and the files it includes (read without
    compiling it): the names an object built into the scene may not take."""
    out: set[str] = set()

    def walk(path: Path, depth: int) -> None:
        try:
            root = ET.parse(path).getroot()
        except (OSError, ET.ParseError):
            return
        out.update(b.get("name") or "" for b in root.iter("body"))
        if depth < 8:
            for inc in root.iter("include"):
                walk(path.parent / (inc.get("file") or ""), depth + 1)

    walk(scene_path(scene), 0)
    out.discard("")
    return frozenset(out)


@lru_cache(maxsize=16)
def scene_objects(scene: str) -> dict[str, str]:
    """The objects scene ``scene`` lets a world place: instance -> class (read from its MJCF
    without compiling it). Empty for the robot alone."""
    path = scene_path(scene)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return {}
    for text in root.iter("text"):
        if text.get("name") == "sctc.objects":
            pairs = (item.split(":", 1) for item in (text.get("data") or "").split())
            return {name: cls for name, cls in pairs}
    return {}
