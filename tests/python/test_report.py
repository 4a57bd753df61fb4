"""The one-page report: a single PDF page with the summary, objective terms, physics checks, convergence
and a panel for every vertical GRF, joint torque, joint force, state and control of the result."""

import re

import crutchgait
import crutchgait_test_support as fixtures
import matplotlib.pyplot as plt
import pytest
from crutchgait import report


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    folder = tmp_path_factory.mktemp("report")
    fixtures.write_synthetic_result(str(folder), nodes=11)
    return crutchgait.load_result(folder)


def _texts(fig) -> str:
    return "\n".join(t.get_text() for ax in fig.axes for t in ax.texts)


def test_one_pdf_page(result, tmp_path):
    path = report.write_report(result, tmp_path / "report.pdf")
    pdf = path.read_bytes()
    assert pdf.startswith(b"%PDF")
    assert len(re.findall(rb"/Type\s*/Page[^s]", pdf)) == 1
    assert [p.name for p in tmp_path.iterdir()] == ["report.pdf"]


def test_a_panel_per_state_and_control(result):
    fig = report.report_figure(result)
    titles = [ax.get_title() for ax in fig.axes]
    states = {report.SIDE_MARK.sub("", n) for n in result.states}
    controls = {report.SIDE_MARK.sub("", n) for n in result.controls}
    assert result.states and result.controls
    for group in states | controls:
        assert any(t.startswith(group.replace("_", " ")) for t in titles), group
    assert "hip flexion [rad]" in titles  # both sides on one panel, in SI units
    hip = fig.axes[titles.index("hip flexion [rad]")]
    assert len(hip.lines) == 2
    assert {"vertical GRF, foot [BW]", "vertical GRF, crutch [BW]", "vertical GRF, all [BW]"} <= set(titles)
    shoulder = fig.axes[titles.index("shoulder joint force [BW]")]  # a joint's load, both sides
    assert len(shoulder.lines) == 2
    assert "crutch grip joint force [BW]" in titles and "ground pelvis joint force [BW]" not in titles
    plt.close(fig)


def test_summary_terms_checks_and_convergence(result, monkeypatch):
    checks = [
        {"name": "no_adhesion", "value": 0.5, "limit": 1.0, "unit": "N", "passed": True, "meaning": ""},
        {
            "name": "stance_sliding:foot_l",
            "value": 0.03,
            "limit": 0.02,
            "unit": "m",
            "passed": False,
            "meaning": "",
        },
    ]
    monkeypatch.setitem(result.metadata, "physics_checks", checks)
    fig = report.report_figure(result)
    text = _texts(fig)
    assert f"status: {result.status}" in text
    assert "pass  no_adhesion: 0.5 (limit 1 N)" in text
    assert "FAIL  stance_sliding:foot_l: 0.03 (limit 0.02 m)" in text
    shoulder = result.joint_load_peaks["shoulder_r"]["force_bw"]
    assert "peak joint force [BW]: " in text and f"shoulder_r {shoulder:.2f}" in text
    wrapped = [line for line in text.splitlines() if line.startswith(("peak joint force", "    "))]
    assert wrapped and all(len(line) <= report.SUMMARY_WIDTH for line in wrapped)
    bars = next(ax for ax in fig.axes if ax.get_title().startswith("objective terms"))
    assert [p.get_width() for p in bars.patches] == pytest.approx(list(result.objective_terms.values()))
    objective = next(ax for ax in fig.axes if ax.get_title() == "objective per iteration (linear)")
    assert objective.get_yscale() == "linear"
    assert list(objective.lines[0].get_ydata()) == pytest.approx(list(result.history["objective"]))
    plt.close(fig)
