"""Size limits of the files a case or a command names (stated in docs/casefile.md).

Each file is measured before it is read, so a huge or runaway file is refused at once, naming the
field, the size and the limit, instead of holding the command (or the server) for minutes.
"""

from __future__ import annotations

from pathlib import Path

from .errors import CaseError

MIB = 1024 * 1024
#: a survey file (CSV or LAS): 100 000 stations of about 40 characters
MAX_SURVEY_FILE_BYTES = 4 * MIB
#: survey stations in a file
MAX_SURVEY_STATIONS = 100_000
#: a log read in blocks (``drillstem field``, ``window.log``, ``torque-drag --log``) that is not
#: CSV (a plain LAS 2.0 file, every curve kept): a year of 1 s rig data in a dozen curves
MAX_LOG_FILE_BYTES = 256 * MIB
#: a CSV (delimited text) log: read keeping only its quantity, time and date columns, about
#: 10 million rows × 30 columns (a well's 1 s log of four months); the memory it takes is
#: measured in docs/model.md ("Large logs"). The web page takes no log upload (its request
#: body limit, ``web.settings``, is 2 MiB)
MAX_CSV_LOG_FILE_BYTES = 2048 * MIB
#: a log read whole (caliper, sweep schedule, torque on bit; a wrapped LAS): reading costs about
#: twenty times the size
MAX_WHOLE_LOG_BYTES = 64 * MIB
#: one line of a log: 1000 curves of 60 characters
MAX_LINE_CHARS = 64 * 1024
#: curves (columns) in a log: rig and MWD logs carry a few hundred at most
MAX_CURVES = 1000


def check_file_size(path: str | Path, limit: int, field: str) -> int:
    """The file's size in bytes; ``CaseError`` naming ``field`` when it exceeds ``limit``."""
    file = Path(path)
    try:
        size = file.stat().st_size
    except OSError as exc:
        raise CaseError(f"{field}: {str(file)!r} cannot be read ({exc.strerror or exc})") from None
    if size > limit:
        raise CaseError(
            f"{field}: {file.name} is {size / MIB:.1f} MiB; at most {limit / MIB:g} MiB "
            "(see docs/casefile.md, file limits)"
        )
    return size


def check_lines(path: str | Path, field: str, max_chars: int = MAX_LINE_CHARS) -> None:
    """Read the file in blocks (never a whole long line at once) and refuse a line longer than
    ``max_chars`` bytes, naming the line."""
    file = Path(path)
    with open(file, "rb") as handle:
        line, carry = 1, 0  # the line being read, and its length so far
        while block := handle.read(1 << 20):
            parts = block.split(b"\n")
            lengths = [carry + len(parts[0])] + [len(p) for p in parts[1:]]
            longest = max(lengths[:-1], default=0) if len(parts) > 1 else 0
            if longest > max_chars or lengths[-1] > max_chars:
                over = next(i for i, n in enumerate(lengths) if n > max_chars)
                raise CaseError(
                    f"{field}: {file.name} line {line + over} is longer than {max_chars} bytes; "
                    f"at most {max_chars} a line (about {MAX_CURVES} curves)"
                )
            line += len(parts) - 1
            carry = lengths[-1]


def count_las_curves(path: str | Path) -> int:
    """The lines of a LAS file's ~Curve section (one per curve), read line by line (call
    ``check_lines`` first: no line is long)."""
    count, inside = 0, False
    with open(path, encoding="utf-8", errors="replace") as handle:
        for line in handle:
            text = line.strip()
            if text.startswith("~"):
                if inside:
                    break
                inside = text[1:2].upper() == "C"
            elif inside and text and not text.startswith("#"):
                count += 1
    return count


def check_curve_count(count: int, field: str, name: str) -> None:
    """Refuse more than ``MAX_CURVES`` curves (columns) in a log."""
    if count > MAX_CURVES:
        raise CaseError(f"{field}: {name} has {count} curves; at most {MAX_CURVES}")
