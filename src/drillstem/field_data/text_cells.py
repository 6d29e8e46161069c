"""The cells of a text column of a large log, held compactly.

A column of ISO 8601 time stamps held as Python strings costs about 80 bytes a row (and
the strings, scattered among the reader's freed cells, keep the allocator's memory from being
given back). ``TextCells`` keeps each block of cells as one string (the cells joined, one byte
a character for ASCII text) and the end of each cell: about 30 bytes a row for a 20-character
stamp. The cells are given back one block at a time (``blocks``), or one by one (iteration).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np


class TextCells:
    """The cells of a text column, a block at a time, each block one string and the ends."""

    def __init__(self) -> None:
        self._blocks: list[tuple[str, np.ndarray]] = []
        self._rows = 0

    def append(self, cells: list[str]) -> None:
        """Add a block of cells (in row order)."""
        if not cells:
            return
        ends = np.cumsum(np.fromiter(map(len, cells), dtype=np.int64, count=len(cells)))
        self._blocks.append(("".join(cells), ends))
        self._rows += len(cells)

    def __len__(self) -> int:
        return self._rows

    def sizes(self) -> list[int]:
        """The rows of each block."""
        return [len(ends) for _, ends in self._blocks]

    def blocks(self) -> Iterator[list[str]]:
        """The cells of each block, as a list of strings (one block alive at a time)."""
        for text, ends in self._blocks:
            starts = np.concatenate(([0], ends[:-1])).tolist()
            yield [text[a:b] for a, b in zip(starts, ends.tolist(), strict=True)]

    def __iter__(self) -> Iterator[str]:
        for block in self.blocks():
            yield from block
