# SPDX-License-Identifier: BSD-3-Clause
"""quartic.run() is `quartic-report run` (docs/design.md §3, "The Python module"): the
same files, byte for byte, the same messages for bad files, a bad argument refused as the
command refuses its flag but named by the keyword, and a failed comparison as
quartic.ComparisonsFailed (the command's exit status 3)."""
import os

import numpy as np
import pytest
import quartic


@pytest.fixture
def starter(cli, tmp_path):
    path = tmp_path / "validation.yaml"
    path.write_text(cli("new", "validation").stdout)
    return path


def files_of(directory):
    return {p.name: p.read_bytes() for p in sorted(directory.iterdir())}


@pytest.mark.parametrize("formats", [None, "png", ["svg", "pdf"]])
def test_run_writes_the_commands_files(cli, tmp_path, starter, formats):
    listed = formats if isinstance(formats, str) or formats is None else ",".join(formats)
    flags = [] if listed is None else ["--format", listed]
    cli("run", starter, "-o", tmp_path / "cli", "--quiet", *flags)
    written = quartic.run(starter, tmp_path / "py", formats)
    ours, theirs = files_of(tmp_path / "py"), files_of(tmp_path / "cli")
    assert sorted(os.path.basename(p) for p in written) == sorted(ours)
    assert all(os.path.dirname(p) == str(tmp_path / "py") for p in written)
    assert ours.keys() == theirs.keys() and len(ours) >= 2
    for name in theirs:
        assert ours[name] == theirs[name], name


def test_run_takes_a_list_and_the_report(cli, tmp_path, starter):
    cli("run", starter, "-o", tmp_path / "cli", "--quiet", "--paper", tmp_path / "cli" / "r.pdf")
    written = quartic.run([str(starter)], str(tmp_path / "py"), paper=tmp_path / "py" / "r.pdf")
    assert written[-1] == str(tmp_path / "py" / "r.pdf")
    assert files_of(tmp_path / "py") == files_of(tmp_path / "cli")


def refused(cli, tmp_path, files, **flags):
    """The command's diagnostics for a run of files that writes nothing (exit 2)."""
    args = [a for k, v in flags.items() for a in ("--" + k, v)]
    r = cli("run", *files, "-o", tmp_path / "cli", "--quiet", *args, check=False)
    assert r.returncode == 2 and not (tmp_path / "cli").exists()
    return r.stderr


def test_a_bad_file_raises_the_commands_diagnostics(cli, tmp_path, starter):
    bad = tmp_path / "bad.yaml"
    bad.write_text(starter.read_text().replace("tolerance: 1e-9", "tolerance: abc")
                   .replace("dpi: 150", "dpi: 150\nbogus: 1"))
    missing = tmp_path / "missing.yaml"
    message = refused(cli, tmp_path, [bad, missing])
    assert message.count("\n") >= 3  # FILE:LINE:COL for each problem, one per line
    with pytest.raises(ValueError) as raised:
        quartic.run([bad, missing], tmp_path / "py")
    assert str(raised.value) == message.rstrip("\n")
    assert not (tmp_path / "py").exists()


@pytest.mark.parametrize(
    "flags,kwargs,message",
    [
        (dict(format="png,png"), dict(formats=["png", "png"]),
         "formats: expected a list of png, pdf, svg, gif and mp4, each once, got 'png' twice in "
         "['png', 'png']"),
        (dict(format="tiff"), dict(formats="tiff"),
         "formats: expected a list of png, pdf, svg, gif and mp4, got ['tiff']"),
        (dict(format="gif"), dict(formats="gif"),
         "formats: expected an experiment that animates (kind attitude, inertia_modulation) for gif, got none"),
        (dict(jobs="0"), dict(jobs=0), "jobs: expected a whole number from 1 to 256, got 0"),
        (dict(html=""), dict(html=""), "html: expected an HTML file name, got ''"),
    ],
)
def test_a_bad_argument_raises_value_error_naming_the_keyword(cli, tmp_path, starter, flags,
                                                              kwargs, message):
    flag = "--" + next(iter(flags))
    assert refused(cli, tmp_path, [starter], **flags).startswith(f"quartic-report run: {flag}: ")
    with pytest.raises(ValueError) as raised:
        quartic.run(starter, tmp_path / "py", **kwargs)
    assert str(raised.value) == message
    assert not (tmp_path / "py").exists()


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(formats=["png", 1]), "formats: expected a str or a sequence of str, got list holding int"),
        (dict(jobs="2"), "jobs: expected an int, got str"),
        (dict(jobs=2.0), "jobs: expected an int, got float"),
        (dict(outdir=3), "outdir: expected a path (str, bytes or os.PathLike), got int"),
        (dict(paper=1.5), "paper: expected a path (str, bytes or os.PathLike), got float"),
    ],
)
def test_a_wrong_type_raises_type_error_naming_the_keyword(tmp_path, starter, kwargs, message):
    kwargs.setdefault("outdir", tmp_path / "py")
    with pytest.raises(TypeError) as raised:
        quartic.run(starter, **kwargs)
    assert str(raised.value) == message
    assert not (tmp_path / "py").exists()


def test_jobs_takes_an_int_and_formats_a_str(cli, tmp_path, starter):
    cli("run", starter, "-o", tmp_path / "cli", "--quiet", "--format", "png", "--jobs", "2")
    quartic.run(starter, tmp_path / "py", "png", jobs=np.int64(2))
    assert files_of(tmp_path / "py") == files_of(tmp_path / "cli")


def test_a_failed_comparison_raises_comparisons_failed(cli, tmp_path, starter):
    strict = tmp_path / "strict.yaml"
    strict.write_text(starter.read_text().replace("tolerance: 1e-9", "tolerance: 1e-300"))
    r = cli("run", strict, "-o", tmp_path / "cli", "--quiet", check=False)
    assert r.returncode == 3
    *failures, summary = r.stderr.splitlines()
    assert failures and summary.startswith("quartic-report run: ")
    with pytest.raises(quartic.ComparisonsFailed) as raised:
        quartic.run(strict, tmp_path / "py")
    assert not isinstance(raised.value, ValueError)
    assert str(raised.value) == summary[len("quartic-report run: ") :]
    assert raised.value.failures == failures
    assert sorted(os.path.basename(p) for p in raised.value.files) == sorted(
        os.listdir(tmp_path / "py"))
    assert files_of(tmp_path / "py") == files_of(tmp_path / "cli")
    # --no-fail: the files, no exception
    assert len(quartic.run(strict, tmp_path / "py2", no_fail=True)) == len(raised.value.files)


@pytest.mark.parametrize("keyword", ["path", "outdir", "paper", "html"])
def test_a_path_with_a_nul_byte_raises_value_error(tmp_path, starter, keyword, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a").write_text(starter.read_text())  # what a cut-short "a\0b.yaml" would read
    args = dict(path=starter, outdir=tmp_path / "py", paper=None, html=None)
    args[keyword] = "a\x00b.yaml" if keyword == "path" else str(tmp_path / "x\x00y")
    with pytest.raises(ValueError, match=f"^{keyword}: expected a path without a NUL byte"):
        quartic.run(args["path"], args["outdir"], paper=args["paper"], html=args["html"])
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["a", starter.name])


def test_no_experiment_raises_value_error_and_writes_nothing(cli, tmp_path):
    r = cli("run", "-o", tmp_path / "cli", check=False)
    assert r.returncode == 2 and not (tmp_path / "cli").exists()
    with pytest.raises(ValueError, match="^path: expected an experiment file"):
        quartic.run([], tmp_path / "py")
    assert not (tmp_path / "py").exists()
