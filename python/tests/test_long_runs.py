"""Long runs of the command line: `simulate` over 1000 revolutions and a Campbell sweep
of 500 speeds keep their memory flat (peak RSS of the process at two run lengths), and Ctrl-C
stops a Campbell sweep, a speed sweep and a simulation after the step under way, keeping
what is complete."""

import csv
import json
import math
import os
import pty
import select
import signal
import subprocess
import sys

import pytest


OMEGA = 30.0  # rad/s
REV = 2 * math.pi / OMEGA  # s
SAMPLES_PER_REV = 16

# A small rotating blade (2 elements) with a tip pulse, so that every series moves.
TINY = f"""name: long-run
rotor: {{omega: {OMEGA}, blades: 1}}
blade:
  axis: [{{x: 0, y: 0, z: 0}}, {{x: 2, y: 0, z: 0}}]
  sections:
    - {{s: 0, I00: 5.0, I20: 0.05, I02: 0.005, EA: 1.0e8, EI_flap: 2.0e4, EI_lag: 4.0e5, GJ: 1.0e4}}
  loads:
    - {{s: 2.0, force: [0, 5.0, 10.0], time: {{type: pulse, start: 0.0, duration: 0.05}}}}
  mesh: {{elements: 2}}
"""

# Runs a command and prints the peak resident set size [kB] of it alone (its parent is this
# small script, not pytest).
PEAK_RSS = ("import resource, subprocess, sys\n"
            "subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)\n"
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n")


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(TINY, encoding="utf-8")
    return path


def peak_rss_kb(*args):
    out = subprocess.run([sys.executable, "-c", PEAK_RSS, *map(str, args)], capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stderr
    return int(out.stdout.split()[-1])


def test_simulate_over_1000_revolutions_keeps_memory_flat(cli, tiny, tmp_path):
    dt = REV / SAMPLES_PER_REV
    peak, files = {}, {}
    for revs in (100, 1000):
        out = tmp_path / f"run{revs}"
        files[revs] = out
        peak[revs] = peak_rss_kb(cli.binary, "simulate", tiny, "--t-end", revs * REV, "--dt", dt,
                                 "--quiet", "--json", out / "sim.json", "--out", out)
    # Holding the series in memory (the JSON tree and its text), as before, took 2.4 kB per
    # sample here: 34 MB more for the 14400 more samples. Streamed: 8 kB more, measured.
    assert peak[1000] - peak[100] < 4096, peak
    # ... and the long run's outputs are complete: every sample, in both files
    result = json.loads((files[1000] / "sim.json").read_text(encoding="utf-8"))
    n = 1000 * SAMPLES_PER_REV + 1
    assert result["completed"] and len(result["t"]) == n
    assert result["t"][-1] == pytest.approx(1000 * REV, rel=1e-12)
    with open(files[1000] / "time_series.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == n
    for k in (0, n // 2, n - 1):
        assert float(rows[k]["t_s"]) == pytest.approx(result["t"][k], rel=1e-9)
        assert float(rows[k]["tip_uz_m"]) == pytest.approx(result["tip_displacement"][k][2],
                                                           rel=1e-9, abs=1e-15)
        assert float(rows[k]["jacobi_J"]) == pytest.approx(result["energy"]["jacobi"][k], rel=1e-9)


def test_a_campbell_sweep_of_500_speeds_keeps_memory_flat(cli, tiny, tmp_path):
    peak = {}
    for speeds in (50, 500):
        peak[speeds] = peak_rss_kb(cli.binary, "campbell", tiny, "--omega-range",
                                   f"0:{OMEGA}:{speeds}", "--modes", "10", "--quiet",
                                   "--json", tmp_path / f"cb{speeds}.json")
    # What a sweep must hold per speed is 6 numbers per branch (frequency, damping ratio,
    # 4 energy fractions: the labels come from the last speed): 0.2 MB for 450 speeds of
    # 10 branches. Anything per speed beyond a few such copies (a mode shape or a matrix
    # kept per speed: 10 branches x 30 DOFs x 16 bytes = 4.8 kB each) would show. The JSON
    # built whole, as before, took 3.3 MB more here; written branch by branch 0.6 MB, measured.
    assert peak[500] - peak[50] < 2048, peak
    assert len(json.loads((tmp_path / "cb500.json").read_text())["omega"]) == 500


def interrupt_after(args, marker):
    """Runs the command with stderr on a pseudo-terminal (so that it reports its progress),
    sends it SIGINT once `marker` has appeared there, reads the terminal to the end; returns
    (exit status, all that was written to the terminal)."""
    try:
        master, slave = pty.openpty()
    except OSError as e:  # no pseudo-terminals here (e.g. a chroot without /dev/pts)
        pytest.skip(f"needs a pseudo-terminal, and none can be opened: {e}")
    proc = subprocess.Popen(list(map(str, args)), stdin=subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    text = b""
    try:
        while marker not in text:
            ready, _, _ = select.select([master], [], [], 120)
            assert ready, text
            try:
                text += os.read(master, 4096)
            except OSError:  # EIO: it closed the terminal, so it ended before the marker
                pytest.fail(f"ended before it wrote {marker!r}: {text!r}")
        proc.send_signal(signal.SIGINT)
        while True:  # read to the end, so that its writes to the terminal never block
            ready, _, _ = select.select([master], [], [], 120)
            assert ready, text
            try:
                chunk = os.read(master, 4096)
            except OSError:  # EIO: the process has closed the terminal
                break
            if not chunk:
                break
            text += chunk
        return proc.wait(timeout=120), text
    finally:
        if proc.poll() is None:
            proc.kill()
        os.close(master)


def assert_leading_speeds(values, count):
    """values are the first len(values) of `count` speeds evenly from 0 to OMEGA."""
    for i, w in enumerate(values):
        assert w == pytest.approx(OMEGA * i / (count - 1), rel=1e-12, abs=1e-300)


def test_ctrl_c_stops_a_campbell_sweep_after_the_current_speed(cli, tiny, tmp_path):
    count = 20000  # far more than run before the interrupt
    out = tmp_path / "cb.json"
    status, text = interrupt_after([cli.binary, "campbell", tiny, "--omega-range",
                                    f"0:{OMEGA}:{count}", "--modes", "3", "--json", out],
                                   b"campbell: 5/")
    assert status == 1, text
    assert b"interrupted after" in text
    result = json.loads(out.read_text(encoding="utf-8"))
    assert result["completed"] is False and result["interrupted"] is True
    done = len(result["omega"])
    assert 5 <= done < count
    assert_leading_speeds(result["omega"], count)
    # The completed speeds are what a complete sweep over them gives (labels at the last).
    complete = cli("campbell", tiny, "--omega-range", f"0:{result['omega'][-1]!r}:{done}",
                   "--modes", "3", tmp=tmp_path)
    assert complete["completed"] is True and complete["interrupted"] is False


def test_ctrl_c_stops_a_speed_sweep_after_the_current_point(cli, tmp_path):
    # The sweep shows its progress after a second: on 40 elements with 3 modes a point takes
    # about 5 ms, so that the 10000 points last far longer (on 2 elements without modes the
    # whole sweep ends in 0.8 s, before any progress).
    count = 10000
    case = tmp_path / "forty.yaml"
    case.write_text(TINY.replace("elements: 2", "elements: 40"), encoding="utf-8")
    out = tmp_path / "sweep.json"
    status, text = interrupt_after([cli.binary, "sweep", case, "--omega-range",
                                    f"0:{OMEGA}:{count}", "--modes", "3", "--json", out],
                                   b" points")
    assert status == 1, text
    assert b"sweep interrupted after" in text
    result = json.loads(out.read_text(encoding="utf-8"))
    assert result["sweep"]["completed"] is False and result["sweep"]["interrupted"] is True
    values = result["sweep"]["values"]
    assert 1 <= len(values) < count and len(result["points"]) == len(values)
    assert_leading_speeds(values, count)
    assert all(p["converged"] for p in result["points"])


def test_ctrl_c_ends_a_simulation_at_the_current_step(cli, tiny, tmp_path):
    dt = REV / SAMPLES_PER_REV
    out = tmp_path / "sim.json"
    status, text = interrupt_after([cli.binary, "simulate", tiny, "--t-end", 1e5 * REV,
                                    "--dt", dt, "--json", out], b"simulate: t = ")
    assert status == 1, text
    assert b"interrupted at t =" in text
    result = json.loads(out.read_text(encoding="utf-8"))
    assert result["completed"] is False and result["interrupted"] is True
    t = result["t"]
    assert 1 < len(t) < 1e5 * SAMPLES_PER_REV
    assert t[-1] == pytest.approx((len(t) - 1) * dt, rel=1e-9)
