"""Shared fixtures: the real PyRoboSim contract and the live vocabulary of its default world, and
PyRoboSim backends shared by the tests of one module."""

from __future__ import annotations

import os
from collections.abc import Iterator
from typing import TYPE_CHECKING

import pytest
from hypothesis import settings


from robot.contract import Contract, load_contract
from robot.gate import Gate
from robot.world import WorldVocabulary

if TYPE_CHECKING:
    from robot.backends.pyrobosim import PyRoboSimBackend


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


def _pyrobosim(realtime: bool) -> Iterator[PyRoboSimBackend]:
    from robot.backends.pyrobosim import PyRoboSimBackend

    backend = PyRoboSimBackend(realtime=realtime)
    try:
        yield backend
    finally:
        backend.shutdown()  # no Lidar or skill thread outlives the module


@pytest.fixture(scope="module")
def shared_backend() -> Iterator[PyRoboSimBackend]:
    """One PyRoboSim backend, as fast as it runs, for the tests of a module; not reset between them."""
    yield from _pyrobosim(realtime=False)


@pytest.fixture(scope="module")
def shared_realtime_backend() -> Iterator[PyRoboSimBackend]:
    """One real-time PyRoboSim backend (actions take long enough to be halted mid-way) for the tests
    of a module; not reset between them."""
    yield from _pyrobosim(realtime=True)


@pytest.fixture
def backend(shared_backend: PyRoboSimBackend) -> PyRoboSimBackend:
    """The module's fast backend, freshly reset for each test."""
    shared_backend.reset()
    return shared_backend


@pytest.fixture
def slow_backend(shared_realtime_backend: PyRoboSimBackend) -> PyRoboSimBackend:
    """The module's real-time backend, freshly reset for each test."""
    shared_realtime_backend.reset()
    return shared_realtime_backend
