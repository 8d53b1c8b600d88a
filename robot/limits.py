"""Size limits of the validation gate, shared by the contract (which sets them) and the parsers."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class Limits(BaseModel):
    """Hard limits of the gate; anything larger is refused before it is examined."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_bytes: int = 1_000_000
    max_nodes: int = 20_000
    max_depth: int = 64
    max_string: int = 256
