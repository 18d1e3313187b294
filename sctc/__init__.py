"""sctc: the Shared Control Template compiler."""

__version__ = "0.1.0"
