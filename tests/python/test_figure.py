# SPDX-License-Identifier: BSD-3-Clause
"""quartic.figure: an experiment's figure in memory, the same bytes as the files
`quartic-report run` writes for it (docs/design.md §3, "The Python module"), its pixels
those of the PNG as Pillow decodes it, from many threads at once."""
import io
import json
import math
import os
import subprocess
import sys
import threading

import numpy as np
import pytest
import quartic
from PIL import Image

from conftest import assert_same_json


def small(cli, kind):
    """A starter of `kind`, made small and quick."""
    text = cli("new", kind).stdout
    return (text.replace("samples: 400", "samples: 40").replace("periods: 3", "periods: 1")
                .replace("dpi: 150", "dpi: 40"))


@pytest.fixture
def experiment(cli, tmp_path):
    """figure.yaml and the files `run` writes for it (PNG, PDF, SVG, JSON)."""
    path = tmp_path / "figure.yaml"
    path.write_text(small(cli, "validation"))
    cli("run", path, "-o", tmp_path / "out", "--format", "png,pdf,svg", "--quiet")
    return path, {p.suffix: p.read_bytes() for p in (tmp_path / "out").iterdir()}


def test_the_bytes_run_writes(experiment):
    path, written = experiment
    for f in (quartic.figure(path), quartic.figure(str(path))):
        assert f.name == "figure" and f.kind == "validation"
        assert f._repr_png_() == written[".png"]
        assert f.png() == written[".png"]
        assert f.pdf() == written[".pdf"]
        assert f.svg() == written[".svg"]
        assert f.data == json.loads(written[".json"])


def test_data_is_the_json_with_the_module_s_numbers(cli, tmp_path):
    """data is NAME.json read as the module's other dicts are: where the file has null (a
    number infinite or not applying) a float that is not finite, never None."""
    path = tmp_path / "arch.yaml"
    path.write_text(cli("new", "archetypes").stdout.replace("dpi: 150", "dpi: 30"))
    cli("run", path, "-o", tmp_path / "out", "--format", "png", "--quiet")
    written = json.loads((tmp_path / "out" / "arch.json").read_text())
    assert written["data"]["archetypes"][0]["oscillation_energy"]["max"] is None
    data = quartic.figure(path).data
    assert_same_json(data, written)
    assert not math.isfinite(data["data"]["archetypes"][0]["oscillation_energy"]["max"])


def test_yaml_text_is_figure_yaml_in_the_current_directory(experiment, monkeypatch):
    path, written = experiment
    monkeypatch.chdir(path.parent)
    f = quartic.figure(path.read_text())
    assert f.name == "figure" and f.png() == written[".png"]
    assert f.data == json.loads(written[".json"])


def test_to_numpy_is_the_png_decoded(experiment):
    path, written = experiment
    pixels = quartic.figure(path).to_numpy()
    decoded = np.asarray(Image.open(io.BytesIO(written[".png"])).convert("RGBA"))
    assert pixels.dtype == np.uint8 and pixels.shape == decoded.shape
    assert pixels.shape[2] == 4 and np.array_equal(pixels, decoded)


def test_a_3d_figure(cli, tmp_path):
    text = (cli("new", "attitude").stdout.replace("\ndpi: 150", "\ndpi: 30")
            .replace("size: [10, 4.5]", "size: [4, 2]"))
    path = tmp_path / "att.yaml"
    path.write_text(text)
    cli("run", path, "-o", tmp_path / "out", "--format", "png", "--quiet")
    assert quartic.figure(path).png() == (tmp_path / "out" / "att.png").read_bytes()


def test_the_still_files_of_an_animated_experiment_draw_no_clip(cli, tmp_path):
    """png(), pdf() and svg() of an experiment that asks for a GIF and an MP4 are the files
    run writes and encode neither clip: with the MP4 module out of reach they still give
    their bytes, in a process where run's MP4 is refused for want of it."""
    text = (cli("new", "attitude").stdout.replace("\ndpi: 150", "\ndpi: 30")
            .replace("size: [10, 4.5]", "size: [4, 2]")
            .replace("animation: []", "animation: [gif, mp4]")
            .replace("animation_frames: 120", "animation_frames: 2")
            .replace("animation_width: 960", "animation_width: 64")
            .replace("animation_height: 540", "animation_height: 64"))
    path = tmp_path / "att.yaml"
    path.write_text(text)
    cli("run", path, "-o", tmp_path / "out", "--format", "png,pdf,svg", "--quiet")
    code = """
import sys, quartic
f = quartic.figure(sys.argv[1])
for ext in ("png", "pdf", "svg"):
    with open(sys.argv[2] + "." + ext, "wb") as out:
        out.write(getattr(f, ext)())
try:
    quartic.run(sys.argv[1], sys.argv[3], formats="mp4")
except Exception as e:
    print(type(e).__name__, e)
"""
    env = dict(os.environ, QUARTIC_VIDEO_MODULE=str(tmp_path / "none" / "quartic_video_mp4.so"))
    r = subprocess.run([sys.executable, "-c", code, path, tmp_path / "mine", tmp_path / "mp4"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "MP4 module" in r.stdout, r.stdout  # the module is out of reach indeed
    for ext in ("png", "pdf", "svg"):
        assert ((tmp_path / ("mine." + ext)).read_bytes()
                == (tmp_path / "out" / ("att." + ext)).read_bytes()), ext
    assert not (tmp_path / "mp4").exists() or not any((tmp_path / "mp4").iterdir())


def test_threads_get_the_same_bytes(experiment):
    path, written = experiment
    figure = quartic.figure(path)
    results = [None] * 6
    start = threading.Barrier(len(results))

    def body(i):
        start.wait()
        results[i] = (figure.png() if i % 2 else quartic.figure(path).png())

    threads = [threading.Thread(target=body, args=(i,)) for i in range(len(results))]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert results == [written[".png"]] * len(results)


def test_what_run_refuses(cli, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(small(cli, "validation").replace("dpi: 40", "dpi: -3"))
    r = cli("check", path, check=False)
    assert r.returncode == 2
    with pytest.raises(ValueError) as raised:
        quartic.figure(path)
    assert str(raised.value) == r.stderr.strip()
    with pytest.raises(ValueError) as raised:
        quartic.figure(tmp_path / "missing.yaml")
    assert "missing.yaml" in str(raised.value)
    with pytest.raises(TypeError) as raised:
        quartic.figure(3)
    assert str(raised.value) == "source: expected a path (str, bytes or os.PathLike), got int"


def test_bad_yaml_text_is_refused_as_check_refuses_figure_yaml(tmp_path, monkeypatch, cli):
    monkeypatch.chdir(tmp_path)
    text = "kind: validation\ndpi: [1,\n"
    (tmp_path / "figure.yaml").write_text(text)
    r = cli("check", "figure.yaml", check=False)
    assert r.returncode == 2 and r.stderr.startswith("figure.yaml:"), r.stderr
    with pytest.raises(ValueError) as raised:
        quartic.figure(text)
    assert str(raised.value) == r.stderr.strip()


def test_a_figure_the_core_refuses_as_check_refuses_it(cli, tmp_path):
    """The readers pass it; building it the core refuses (a distance whose moments of
    inertia overflow): said against the file, as check says it."""
    path = tmp_path / "map.yaml"
    path.write_text(cli("new", "harmonic_map").stdout.replace("\n  range: [0, 3] ",
                                                               "\n  range: [0, 1e300] ", 1))
    r = cli("check", path, check=False)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{path}: error: expected a figure the core can compute, got "), \
        r.stderr
    with pytest.raises(ValueError) as raised:
        quartic.figure(path)
    assert str(raised.value) == r.stderr.strip()
