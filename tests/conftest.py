"""Shared fixtures: the real PyRoboSim contract and the live vocabulary of its default world."""

from __future__ import annotations

import pytest

from robot.contract import Contract, load_contract
from robot.gate import Gate
from robot.world import WorldVocabulary


@pytest.fixture(scope="session")
def contract() -> Contract:
    return load_contract("pyrobosim")


@pytest.fixture(scope="session")
def vocabulary() -> WorldVocabulary:
    from robot.backends.pyrobosim import PyRoboSimBackend

    backend = PyRoboSimBackend()
    try:
        return backend.vocabulary()
    finally:
        backend.shutdown()


@pytest.fixture(scope="session")
def gate(contract: Contract, vocabulary: WorldVocabulary) -> Gate:
    return Gate(contract, vocabulary)
