"""How the figures key their lines: each side of a result in the colour and style of its role (`limbs`),
several results one colour each with the role in the style (so the injured legs of all runs share one
style, whichever anatomical side is injured), bars below the data of each panel where each foot and crutch
is in stance (`stance`), and one legend per figure, below the panels."""

from __future__ import annotations

from matplotlib.lines import Line2D

from .limbs import ROLE_COLOURS, SIDE_STYLES, LimbKey
from .panel_grid import PanelFigure
from .stance import contact_stances

ROLE_ORDER = {"injured": 0, "healthy": 1}
#: Height of one stance bar, as a share of the panel height.
STANCE_BAR = 0.035


class LineStyler:
    """Colour, style and legend words of the lines of one or several results."""

    def __init__(self, results, labels=None):
        self.results = list(results)
        self.labels = labels
        self.keys = [LimbKey.of(r) for r in self.results]

    def __iter__(self):
        return iter(enumerate(self.results))

    def colour(self, ri: int, side: str) -> str:
        return f"C{ri}" if len(self.results) > 1 else self.keys[ri].colour(side)

    def label(self, ri: int, words: str) -> str:
        return f"{self.labels[ri]}: {words}" if self.labels else words

    def side_words(self, ri: int, side: str, noun: str = "side") -> str:
        """'injured side (right)', 'healthy foot (left)', 'right side' without roles, 'pelvis and trunk'."""
        return "pelvis and trunk" if side == "centre" else self.keys[ri].words(side, noun)

    def plot(self, ax, ri: int, side: str, x, y, noun: str = "side", **extra):
        """A line of one side of result ri."""
        options = {
            "color": self.colour(ri, side),
            "label": self.label(ri, self.side_words(ri, side, noun)),
            "gid": self.keys[ri].role(side),  # the legend orders by it
        }
        ax.plot(x, y, self.keys[ri].style(side), **(options | extra))

    def plot_crutch(self, ax, ri: int, side: str, x, y):
        """A crutch's line: green for one result, right solid and left dashed, 'right crutch'."""
        colour = f"C{ri}" if len(self.results) > 1 else ROLE_COLOURS["crutch"]
        ax.plot(x, y, SIDE_STYLES.get(side, "-"), color=colour, label=self.label(ri, f"{side} crutch"))


def stance_rows(result) -> list[tuple[str, str, str, float]]:
    """(contact, legend words, colour, opacity) of the stance bars from the bottom: injured foot first,
    crutches last (the left one lighter)."""
    key = LimbKey.of(result)
    rows = []
    for side in key.sides_by_role():
        for name in result.grf:
            info = result.contact_info(name)
            if info.get("side") == side and info["kind"] == "foot":
                rows.append((name, f"{key.words(side, 'foot')} stance", key.colour(side), 0.55))
    for name in result.grf:
        info = result.contact_info(name)
        if info["kind"] == "crutch":
            side = info.get("side", "")
            alpha = 0.3 if side == "left" else 0.55
            rows.append((name, f"{side} crutch stance".strip(), ROLE_COLOURS["crutch"], alpha))
    return rows


def shade_stance(ax, result, stances=None):
    """Stance bars in a band added below the panel's data, one row per foot and crutch."""
    stances = stances or contact_stances(result)
    rows = stance_rows(result)
    low, high = ax.get_ylim()
    band = len(rows) * STANCE_BAR + 0.02
    ax.set_ylim(low - band / (1.0 - band) * (high - low), high)
    for row, (name, words, colour, alpha) in enumerate(rows):
        for k, (start, end) in enumerate(stances[name]):
            ax.axvspan(
                start,
                end,
                ymin=row * STANCE_BAR,
                ymax=(row + 1) * STANCE_BAR,
                color=colour,
                alpha=alpha,
                lw=0,
                label=words if k == 0 else None,
            )


def legend_handles(axes, extra=()) -> list:
    """Every labelled line of the panels once (the injured sides before the healthy ones before the rest),
    then `extra`, then the stance bars."""
    lines, bars, seen = [], [], set()
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            if label not in seen:
                seen.add(label)
                (lines if isinstance(handle, Line2D) else bars).append(handle)
    lines.sort(key=lambda h: ROLE_ORDER.get(h.get_gid(), len(ROLE_ORDER)))
    return [*lines, *extra, *bars]


def finish(panels: PanelFigure, title: str, styler: LineStyler, extra=()):
    """Stance bars (one result), one legend of every line and bar below the panels, the title."""
    if len(styler.results) == 1:
        stances = contact_stances(styler.results[0])
        for ax in panels.axes:
            shade_stance(ax, styler.results[0], stances)
    handles = legend_handles(panels.axes, extra)
    if handles:
        panels.legend(handles)
    panels.title(title)
    return panels.fig
