# SPDX-License-Identifier: BSD-3-Clause
"""quartic.run() from many threads at once, and interrupted by Ctrl-C (docs/design.md §3,
"The Python module"): the same bytes as the command, whatever the threads do, and a
SIGINT that raises KeyboardInterrupt within a fraction of a second, leaving no temporary."""
import os
import subprocess
import sys
import textwrap
import threading

import pytest
import quartic


def files_of(directory):
    return {p.name: p.read_bytes() for p in sorted(directory.iterdir())}


@pytest.fixture
def experiments(cli, tmp_path):
    """Eight small experiments (many sets, so that threads rename at once) and the
    command's files for them."""
    paths = []
    for i in range(8):
        path = tmp_path / f"fig{i}.yaml"
        text = cli("new", "validation").stdout.replace("samples: 400", "samples: 40")
        path.write_text(text.replace("periods: 3", "periods: 1").replace("dpi: 150", "dpi: 30"))
        paths.append(path)
    cli("run", *paths, "-o", tmp_path / "cli", "--quiet")
    return paths, files_of(tmp_path / "cli")


def run_in_threads(count, target):
    """target(i) on `count` threads at once; each one's exception, or None. A thread that
    has not ended after two minutes fails the test (daemon: it cannot keep pytest alive)."""
    errors = [None] * count
    start = threading.Barrier(count)

    def body(i):
        try:
            start.wait()
            target(i)
        except BaseException as e:  # noqa: B036 (reported below)
            errors[i] = e

    threads = [threading.Thread(target=body, args=(i,), daemon=True) for i in range(count)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not any(t.is_alive() for t in threads), "a thread hangs in quartic.run"
    return errors


@pytest.mark.parametrize("count", [2, 8])
def test_threads_into_their_own_directories(tmp_path, experiments, count):
    paths, theirs = experiments
    def target(i):
        for _ in range(3):
            quartic.run(paths, tmp_path / f"py{i}", jobs=1)

    errors = run_in_threads(count, target)
    assert errors == [None] * count
    for i in range(count):
        assert files_of(tmp_path / f"py{i}") == theirs, i


@pytest.mark.parametrize("count", [2, 8])
def test_threads_into_one_directory(tmp_path, experiments, count):
    paths, theirs = experiments
    def target(i):
        for _ in range(3):
            quartic.run(paths, tmp_path / "shared", jobs=2)

    errors = run_in_threads(count, target)
    assert errors == [None] * count
    assert files_of(tmp_path / "shared") == theirs


# A long run (animations of many frames) in a child process, interrupted by SIGINT once it
# has run for a while; it prints how long KeyboardInterrupt took to come.
CHILD = textwrap.dedent("""
    import os, signal, sys, threading, time
    import quartic
    outdir, delay, experiments = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
    sent = []
    def interrupt():
        time.sleep(delay)
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=interrupt, daemon=True).start()
    try:
        quartic.run(experiments, outdir, jobs=2)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted", time.monotonic() - sent[0])
""")


def test_ctrl_c_interrupts_a_run_at_once_and_leaves_nothing(cli, tmp_path):
    text = cli("new", "attitude").stdout
    # A small still figure (drawn with no check inside it), then many frames.
    text = (text.replace("animation: []", "animation: [gif, mp4]")
                .replace("\ndpi: 150", "\ndpi: 30").replace("size: [10, 4.5]", "size: [4, 2]")
                .replace("\nframes: 6 ", "\nframes: 2 ")
                .replace("animation_frames: 120", "animation_frames: 2000")
                .replace("animation_width: 960", "animation_width: 320")
                .replace("animation_height: 540", "animation_height: 180"))
    experiments = []
    for i in range(4):  # 8000 frames: more than 20 s on an idle machine
        experiments.append(tmp_path / f"long{i}.yaml")
        experiments[-1].write_text(text)
    for delay in ("4", "8"):  # in the animations' frames
        outdir = tmp_path / f"out{delay}"
        r = subprocess.run([sys.executable, "-c", CHILD, outdir, delay, *experiments],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        word, *took = r.stdout.split()
        assert word == "interrupted", r.stdout
        assert float(took[0]) < 0.5, r.stdout
        assert not outdir.exists() or list(outdir.iterdir()) == []
