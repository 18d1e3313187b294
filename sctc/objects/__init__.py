"""The object database (classes, frames, inheritance) and world files (instances, poses)."""

from sctc.objects.db import ClassInfo, FrameSpec, ObjectDB, load_db
from sctc.objects.world import Instance, World, load_world

__all__ = ["ClassInfo", "FrameSpec", "ObjectDB", "load_db", "Instance", "World", "load_world"]
