"""The model demo: builds the default subject in its three model variants, prints what they are, checks
them against physics, writes the model files (TOML, URDF, OpenSim) and draws them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .models import reference_model

DIMENSIONS = ("2d", "2.5d", "3d")


def describe(model) -> dict:
    """Figures of a model in its default (standing) pose."""
    q = model.default_configuration()
    points = model.point_positions(q)
    heights = [p[1] for p in points.values()]
    crutch = {side: points[f"crutch_tip_{side}"] for side in ("r", "l") if f"crutch_tip_{side}" in points}
    weight = model.total_mass * -model.gravity[1]
    # Inverse dynamics of the standing pose at rest: the root must carry the whole weight (the free pelvis
    # "residual" equals m g) — a physics check of the model and the algorithm together.
    tau = model.inverse_dynamics(q, np.zeros(model.nq), np.zeros(model.nq))
    ty = model.coordinate_names.index("pelvis_ty")
    return {
        "coordinates": model.nq,
        "bodies": len(model.body_names),
        "mass_kg": model.total_mass,
        "com_height_m": float(model.center_of_mass(q)[1]),
        "top_m": float(max(heights)),
        "crutch_tip_z_m": {side: float(p[2]) for side, p in crutch.items()},
        "weight_n": weight,
        "root_vertical_force_n": float(tau[ty]),
    }


def run(out_dir: str | Path, subject: str = "female_160cm_60kg", show=print) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .stick_figure import draw

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(2, len(DIMENSIONS), figsize=(4 * len(DIMENSIONS), 8))
    show(f"crutchgait model demo — subject {subject}")
    show(
        f"{'model':<8}{'coords':>7}{'bodies':>7}{'mass kg':>9}{'CoM m':>7}{'top m':>7}"
        f"{'crutch tip z (r, l) m':>24}{'root Fy / weight':>18}"
    )
    for column, dimension in enumerate(DIMENSIONS):
        model = reference_model(subject, dimension)
        d = describe(model)
        tips = ", ".join(f"{v:+.3f}" for v in d["crutch_tip_z_m"].values())
        show(
            f"{dimension:<8}{d['coordinates']:>7}{d['bodies']:>7}{d['mass_kg']:>9.2f}{d['com_height_m']:>7.3f}"
            f"{d['top_m']:>7.3f}{tips:>24}{d['root_vertical_force_n'] / d['weight_n']:>18.6f}"
        )
        stem = out / f"{subject}_{dimension.replace('.', '_')}"
        model.save(f"{stem}.toml")
        model.export_urdf(f"{stem}.urdf")
        model.export_osim(f"{stem}.osim")
        q = model.default_configuration()
        for row, view in enumerate(("sagittal", "frontal")):
            ax = axes[row, column]
            draw(ax, model, q, view=view)
            ax.set_title(f"{dimension} — {view}")
    fig.tight_layout()
    figure = out / "models.png"
    fig.savefig(figure, dpi=110)
    plt.close(fig)
    show(f"wrote the model files (.toml, .urdf, .osim) and {figure}")
    return figure
