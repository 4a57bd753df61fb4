"""Figures as grids of equal panels laid out with fixed margins in inches, and an optional legend in a band
below them. No layout engine: constrained and tight layout measure every text again at every save, which
took most of the plotting time; these figures have the same few texts per panel, so fixed margins fit."""

from __future__ import annotations

import math
from dataclasses import dataclass

import matplotlib.pyplot as plt

#: Height of one legend row [in].
LEGEND_ROW = 0.22


@dataclass
class PanelGrid:
    """Panel size and margins [in]: `left` holds the y labels of the first column, `column_gap` those of the
    next (and a right-hand axis), `row_gap` the x label of a row and the title of the next."""

    panel: tuple[float, float] = (3.2, 2.3)
    left: float = 0.8
    right: float = 0.2
    top: float = 0.6
    bottom: float = 0.55
    column_gap: float = 0.9
    row_gap: float = 0.8


class PanelFigure:
    """A figure of `count` panels in rows of `columns` (the unused cells of the last row removed)."""

    def __init__(self, count: int, columns: int, grid: PanelGrid | None = None):
        self.grid = grid or PanelGrid()
        self.rows = max(1, math.ceil(count / columns))
        self.columns = min(columns, max(count, 1))
        self.legend_height = 0.0
        self.fig, axes = plt.subplots(self.rows, self.columns, squeeze=False)
        cells = list(axes.ravel())
        for ax in cells[count:]:
            self.fig.delaxes(ax)
        self.axes = cells[:count]
        self._arrange()

    def _arrange(self):
        g = self.grid
        width = g.left + g.right + self.columns * g.panel[0] + (self.columns - 1) * g.column_gap
        bottom = g.bottom + self.legend_height
        height = g.top + bottom + self.rows * g.panel[1] + (self.rows - 1) * g.row_gap
        self.fig.set_size_inches(width, height)
        self.fig.subplots_adjust(
            left=g.left / width,
            right=1 - g.right / width,
            top=1 - g.top / height,
            bottom=bottom / height,
            wspace=g.column_gap / g.panel[0],
            hspace=g.row_gap / g.panel[1],
        )

    def title(self, text: str):
        """The figure's title in the top margin, clear of the first row's panel titles."""
        height = self.fig.get_size_inches()[1]
        self.fig.suptitle(text, y=1 - 0.08 / height, va="top")

    def legend(self, handles, columns: int = 4):
        """One legend for the whole figure in a band below the panels."""
        columns = max(1, min(columns, len(handles)))
        self.legend_height = 0.15 + LEGEND_ROW * math.ceil(len(handles) / columns)
        self._arrange()
        self.fig.legend(
            handles=handles, loc="lower center", ncol=columns, fontsize="small", bbox_to_anchor=(0.5, 0.01)
        )
