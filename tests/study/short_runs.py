"""A short time run for the time-run studies: an example cut to a few seconds of simulated time."""

from __future__ import annotations

from drillstem.case.loader import load_case
from drillstem.examples import example_path
from drillstem.well.survey_io import portable_mapping


def short_run(name: str = "C4", duration: float = 1.0) -> dict:
    """The example's case mapping with a ``duration`` s run (0.2 s spin-up, summaries from
    half-way), samples every 0.01 s: about 0.1 s of computing per point for C4 and 1 s."""
    data = portable_mapping(load_case(example_path(name)))
    data["simulation"].update(
        duration=duration, output_interval=0.01, spin_up=0.2, summary_start=duration / 2
    )
    return data
