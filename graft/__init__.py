"""Graft: contract-grounded behavior-tree synthesis (robot side in ``robot``, operator side in ``console``)."""

__version__ = "0.1.0"
