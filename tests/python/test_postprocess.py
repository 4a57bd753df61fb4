"""Post-processing after a solve: every planned file written completely or not at all, result.json saying
which; Ctrl-C keeps what is finished, prints one line and records the rest; the CLI prints the summary
before plotting and exits with 3 when post-processing is interrupted."""

import json
import signal
import subprocess
import sys

import crutchgait
import crutchgait_test_support as fixtures
import pytest
from crutchgait import animation, plots, postprocess
from matplotlib.figure import Figure
from PIL import Image


@pytest.fixture
def result(tmp_path):
    fixtures.write_synthetic_result(str(tmp_path / "run"), nodes=11)
    return crutchgait.load_result(tmp_path / "run")


def _record(result) -> dict:
    return json.loads((result.path / "result.json").read_text())["postprocessing"]


def _partial_files(folder) -> list[str]:
    return [str(p) for p in folder.rglob("*") if ".partial" in p.name]


def _planned(result) -> list[str]:
    return [f for o in postprocess.planned_outputs(result) for f in o.files]


def _interrupt(*args, **kwargs):
    raise KeyboardInterrupt


def test_every_planned_file_is_written_and_recorded(result):
    record = postprocess.postprocess(result, postprocess.planned_outputs(result), show=None)
    planned = _planned(result)
    assert planned[0] == "plots/grf.png" and all(f.endswith(".png") for f in planned[:-3])
    assert planned[-3:] == ["animation.gif", "animation.mp4", "frames.png"]
    assert _record(result) == record.as_json()
    assert record.written == planned and record.not_written == [] and not record.interrupted
    assert set(record.seconds) == {"plots", "animation", "frame strip"}
    assert _partial_files(result.path) == []
    assert crutchgait.load_result(result.path).status == result.status  # result.json still reads


def test_ctrl_c_during_the_animation_keeps_the_plots(result, monkeypatch, capsys):
    render = animation.AnimationScene.render

    def render_three_frames(self, i, words):
        if i == 3:
            raise KeyboardInterrupt
        return render(self, i, words)

    monkeypatch.setattr(animation.AnimationScene, "render", render_three_frames)
    with pytest.raises(postprocess.PostprocessingInterrupted) as stopped:
        postprocess.postprocess(result, postprocess.planned_outputs(result), show=None)
    record = _record(result)
    assert record["interrupted"]
    assert (
        record["not_written"] == stopped.value.not_written == ["animation.gif", "animation.mp4", "frames.png"]
    )
    assert record["written"] == [f for f in _planned(result) if f.startswith("plots/")]
    for name in record["written"]:
        if name.endswith(".png"):
            with Image.open(result.path / name) as image:
                image.verify()  # complete files
    assert not (result.path / "animation.gif").exists() and not (result.path / "animation.mp4").exists()
    assert _partial_files(result.path) == []
    err = capsys.readouterr().err
    kept = len(record["written"])
    assert err.count("\n") == 1
    assert err.startswith(f"interrupted during the animation: kept {kept} finished files")


def test_ctrl_c_while_a_figure_is_saved_leaves_no_truncated_file(result, monkeypatch):
    save = Figure.savefig

    def save_half_then_interrupt(self, path, **options):
        if "joint_angles" in str(path):
            path.write_bytes(b"\x89PNG truncated")
            raise KeyboardInterrupt
        return save(self, path, **options)

    monkeypatch.setattr(Figure, "savefig", save_half_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        postprocess.postprocess(result, postprocess.planned_outputs(result), show=None)
    record = _record(result)
    assert record["written"] == ["plots/grf.png"]
    assert record["not_written"][0] == "plots/joint_angles.png"
    assert not (result.path / "plots" / "joint_angles.png").exists()
    assert _partial_files(result.path) == []


def test_files_of_an_earlier_run_are_not_taken_for_this_one(result, monkeypatch):
    (result.path / "frames.png").write_bytes(b"from an earlier run into this folder")
    monkeypatch.setattr(plots, "plot_all", _interrupt)
    with pytest.raises(postprocess.PostprocessingInterrupted):
        postprocess.postprocess(result, postprocess.planned_outputs(result), show=None)
    assert not (result.path / "frames.png").exists()
    assert _record(result)["written"] == [] and "frames.png" in _record(result)["not_written"]


def test_an_error_is_recorded_and_raised(result, monkeypatch):
    def broken(*args, **kwargs):
        raise RuntimeError("no room")

    monkeypatch.setattr(plots, "plot_all", broken)
    with pytest.raises(RuntimeError, match="no room"):
        postprocess.postprocess(result, postprocess.planned_outputs(result), show=None)
    assert _record(result)["error"] == "plots: RuntimeError: no room"


def test_cli_summary_before_the_plots_and_ctrl_c_during_the_animation(tmp_path):
    config = tmp_path / "short.toml"
    config.write_text("[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n")
    proc = subprocess.Popen(
        [sys.executable, "-m", "crutchgait", "solve", str(config), "-o", str(tmp_path / "run")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    lines = []
    for line in proc.stdout:
        lines.append(line)
        if line.startswith("wrote the plots"):
            proc.send_signal(signal.SIGINT)  # during the animation
            break
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 3, stderr
    summary = next(i for i, line in enumerate(lines) if line.startswith("status: maximum iterations"))
    result_line = next(i for i, line in enumerate(lines) if line.startswith("result: "))
    assert summary < result_line < len(lines) - 1  # the summary came before the plots were written
    assert "Traceback" not in stderr
    assert stderr.strip().count("\n") == 0 and stderr.startswith("interrupted during the animation")
    record = json.loads((tmp_path / "run" / "result.json").read_text())["postprocessing"]
    assert record["interrupted"] and "animation.mp4" in record["not_written"]
    assert (tmp_path / "run" / "plots" / "grf.png").is_file()
    assert _partial_files(tmp_path / "run") == []
