"""Every LAS sample file that lasio publishes is read, or refused with a message naming the file.

lasio's wheel ships no LAS files; its source distribution on PyPI carries ~120 (standards
examples and its own test files: LAS 1.2, 2.0 and 3.0, wrapped, odd encodings, nulls, text in
data, negative STEP, broken headers). The test takes them from ``DRILLSTEM_LASIO_SAMPLES`` (a
folder), the installed lasio package, or downloads lasio's sdist once with pip into pytest's
cache (only the ``*.las`` members are kept); it is skipped, saying why, when none is reachable.
They are lasio's public samples, not field data, and are not copied into this repository.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
import time
from pathlib import Path

import numpy as np
import pytest

from drillstem.case.errors import CaseError
from drillstem.field_data.drilling_log import DrillingLog
from drillstem.field_data.logs import read_log

SECONDS_PER_FILE = 10.0


def _from_sdist(cache: Path) -> list[Path]:
    folder = cache / "las"
    if not any(folder.rglob("*.las")):
        download = cache / "sdist"
        download.mkdir(parents=True, exist_ok=True)
        command = [sys.executable, "-m", "pip", "download", "--no-deps", "--no-binary", ":all:"]
        command += ["--quiet", "--disable-pip-version-check", "lasio", "-d", str(download)]
        try:
            subprocess.run(command, check=True, timeout=180, capture_output=True)
        except (subprocess.SubprocessError, OSError):
            return []
        for archive in download.glob("lasio-*.tar.gz"):
            with tarfile.open(archive) as tar:
                members = [m for m in tar.getmembers() if m.isfile() and m.name.endswith(".las")]
                tar.extractall(folder, members=members, filter="data")
    return sorted(folder.rglob("*.las"))


@pytest.fixture(scope="module")
def lasio_samples(request, tmp_path_factory) -> list[Path]:
    import lasio

    given = os.environ.get("DRILLSTEM_LASIO_SAMPLES")
    if given:
        return sorted(Path(given).rglob("*.las"))
    shipped = sorted(Path(lasio.__file__).parent.rglob("*.las"))
    if shipped:
        return shipped
    cache = getattr(request.config, "cache", None)  # None with -p no:cacheprovider
    folder = cache.mkdir("lasio_samples") if cache else tmp_path_factory.mktemp("lasio_samples")
    files = _from_sdist(Path(folder))
    if not files:
        pytest.skip("lasio's wheel ships no LAS files and its sdist could not be downloaded")
    return files


def test_every_lasio_sample_reads_or_is_refused_by_name(lasio_samples):
    assert len(lasio_samples) >= 50
    read, refused = {}, {}
    for path in lasio_samples:
        start = time.perf_counter()
        try:
            log = read_log(path)
        except CaseError as exc:
            refused[path] = str(exc)
            assert str(path) in str(exc), str(exc)
        else:
            assert isinstance(log, DrillingLog)
            read[path] = log
            if log.index == "depth" and len(log.frame) > 1:
                depth = log.frame.index.to_numpy()
                for number in log.section_numbers:
                    assert np.all(np.diff(depth[log.sections == number]) >= 0), path
        assert time.perf_counter() - start < SECONDS_PER_FILE, path
    assert len(read) >= 0.7 * len(lasio_samples), refused


def test_lasio_sample_las_negative_step_is_sorted(lasio_samples):
    samples = [p for p in lasio_samples if p.name == "sample.las" and "1.2" in p.parts]
    assert samples, "lasio's 1.2/sample.las is among the samples"
    log = read_log(samples[0])
    assert log.frame.index.tolist() == [1669.75, 1669.875, 1670.0]
    # DT is written in US/M: 123.45 µs/m is 37.6276 µs/ft
    assert log.frame["sonic"].to_numpy() == pytest.approx([123.45 * 0.3048] * 3, rel=1e-12)
    assert any("negative STEP" in note for note in log.notes)
