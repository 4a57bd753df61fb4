"""Writes docs/figures/contact_schedules.png, the contact schedule of every gait pattern (docs/gait.md)."""

from pathlib import Path

from crutchgait.patterns import plot_contact_schedules

if __name__ == "__main__":
    out = plot_contact_schedules(Path(__file__).resolve().parents[1] / "docs" / "figures" / "contact_schedules.png")
    print(f"wrote {out}")
