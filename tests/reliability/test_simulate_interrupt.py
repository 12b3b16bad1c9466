"""Ctrl-C during `airship simulate` writes what was flown so far, atomically, marked incomplete."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.resources import scenarios_dir
from airship_cli.results.hdf5 import completeness
from airship_cli.results.hdf5_sim import read_simulation
from airship_cli.simulation.integrate import INTERRUPTED
from airship_cli.simulation.interrupt import sigint_stops
from tests.reliability.signals import interrupt, interrupt_then_kill

_register_commands()
runner = CliRunner()

LONG_FLIGHT = """\
kind: simulation
name: long
initial:
  trim: {scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}
phases:
  - name: level
    hold: {}
    until: {time_s: 100000}
  - name: after
    hold: {}
    until: {time_s: 10}
integrator: {max_step_s: 0.001}
output: {sample_rate_hz: 1.0}
"""

# `airship simulate`, with a marker file touched when the first phase starts integrating (not before:
# a Ctrl-C while the trims are found is a plain interrupt, exit 130 and no file)
DRIVER = """\
import pathlib
import sys

import airship_cli.simulation.stepping as stepping

real = stepping.solve


def marked(*args, **kwargs):
    pathlib.Path({marker!r}).touch()
    return real(*args, **kwargs)


stepping.solve = marked
from airship_cli.cli import main

sys.argv = ["airship", *sys.argv[1:]]
main()
"""


def _start(tmp_path):
    shutil.copy(scenarios_dir() / "straight_level.yaml", tmp_path)
    (tmp_path / "long.yaml").write_text(LONG_FLIGHT)
    marker = tmp_path / "flying"
    (tmp_path / "driver.py").write_text(DRIVER.format(marker=str(marker)))
    target = tmp_path / "long.h5"
    process = subprocess.Popen([sys.executable, str(tmp_path / "driver.py"), "simulate", str(tmp_path / "long.yaml"),
                                "-o", str(target), "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env={**os.environ, "CI": "1"})
    deadline = time.monotonic() + 60.0
    while not marker.exists():
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            raise AssertionError(f"the flight never started: {process.communicate()}")
        time.sleep(0.05)
    return process, target


def test_sigint_during_simulate_writes_the_flight_so_far_marked_incomplete(tmp_path):
    process, target = _start(tmp_path)
    out, err = interrupt(process, 1.0)
    assert process.returncode == 130, (out, err)
    assert "interrupted" in err and "marked incomplete" in err
    result = read_simulation(target)
    assert result.complete is False and result.incomplete_reason == "interrupted"
    run = result.runs["long"]
    assert [p.name for p in run.phases] == ["level"]           # the second phase was not flown
    level = run.phases[0]
    assert level.end_reason == INTERRUPTED and level.status == "incomplete"
    assert run.status == "incomplete" and "not flown: after" in run.message
    assert 0.0 < level.t_end < 100000.0
    assert len(run.time) >= 2 and run.time[-1] <= level.t_end
    assert np.all(np.diff(run.time) == 1.0)                    # the 1 Hz samples flown until the interrupt
    assert not list(tmp_path.glob(".long.h5.*.tmp"))
    res = runner.invoke(app, ["plot", str(target), "-o", str(tmp_path / "figs")])
    assert res.exit_code == 0, res.output
    assert "incomplete (interrupted)" in res.output


def test_kill_9_after_sigint_during_simulate_leaves_no_complete_looking_file(tmp_path):
    process, target = _start(tmp_path)
    interrupt_then_kill(process)                    # dies at once, perhaps while writing the file
    if target.exists():                             # the rename happened before the kill: a whole file
        assert completeness(target) == (False, "interrupted")
        assert read_simulation(target).complete is False


def test_the_first_sigint_sets_the_stop_flag_and_a_second_raises():
    stop = threading.Event()
    with sigint_stops(stop):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.01)
        assert stop.is_set()
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.5)
        except KeyboardInterrupt:
            pass
        else:
            raise AssertionError("the second Ctrl-C did not raise KeyboardInterrupt")
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_outside_the_main_thread_sigint_handling_is_left_alone():
    seen = []

    def worker():
        with sigint_stops(threading.Event()):
            seen.append(signal.getsignal(signal.SIGINT))

    thread = threading.Thread(target=worker)
    thread.start()
    thread.join()
    assert seen == [signal.default_int_handler]
