"""Shared fixtures: the real PyRoboSim contract and the live vocabulary of its default world."""

from __future__ import annotations

import os

import pytest
from hypothesis import settings


from robot.contract import Contract, load_contract
from robot.gate import Gate
from robot.world import WorldVocabulary


#: The test run fuzzes reproducibly, so a green run on one machine is green on the next;
#: HYPOTHESIS_PROFILE=explore draws fresh examples (bench/fuzz_gate.py runs the long random search).
settings.register_profile("ci", derandomize=True, database=None)
settings.register_profile("explore")
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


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
