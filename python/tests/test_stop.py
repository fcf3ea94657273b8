"""Ctrl-C during tdem.run: the run stops at its next safe point with a checkpoint, as the command
line does, KeyboardInterrupt reaches the caller, Python's own handler is back afterwards, and
resume=True finishes the run."""

import json
import signal
import threading
import time

import pytest

import tdem
from conftest import cpp_case, edited

# ResumeTest's case (150 spheres: settle, compress to two targets, heat) without its periodic
# checkpoints: the first checkpoint is settling's last, written as compression begins.
STOPPED_CASE = edited(cpp_case("ResumeTest.cpp", "kCase"),
                      ("checkpoint_steps = 2000\n", "plots = false\n"))


def interrupt_when_settled(checkpoints, done):
    """SIGINT to this process once a checkpoint file exists (the run is compressing), unless the
    run ended first."""
    while not done.is_set():
        if any(checkpoints.glob("*.tdemckpt")):
            signal.raise_signal(signal.SIGINT)
            return
        time.sleep(0.005)


def test_ctrl_c_stops_the_run_with_a_checkpoint_and_resume_finishes_it(tmp_path):
    case = tdem.Case.from_toml(STOPPED_CASE)
    python_handler = signal.getsignal(signal.SIGINT)
    out = tmp_path / "out"
    done = threading.Event()
    watcher = threading.Thread(target=interrupt_when_settled, args=(out / "checkpoints", done))
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt) as stopped:
            tdem.run(case, output=out, threads=1)
    finally:
        done.set()
        watcher.join()
    assert "SIGINT: checkpoint written at compress step" in str(stopped.value)
    assert signal.getsignal(signal.SIGINT) is python_handler
    assert not (out / "summary.json").exists()

    summary = tdem.run(case, output=out, threads=1, resume=True)
    assert summary["resumed_at_stage"] == "compress"
    assert json.loads((out / "summary.json").read_text())["heat"]
