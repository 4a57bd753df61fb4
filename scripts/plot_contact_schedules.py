"""Writes docs/figures/contact_schedules.png, the contact schedule of every gait pattern (docs/gait.md)."""

from pathlib import Path

from crutchgait.patterns import plot_contact_schedules

if __name__ == "__main__":
    docs = Path(__file__).resolve().parents[1] / "docs"
    out = plot_contact_schedules(docs / "figures" / "contact_schedules.png")
    print(f"wrote {out}")
