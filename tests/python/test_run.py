"""quartic.run() is `quartic-report run` (docs/design.md §3, "The Python module"): the
same files, byte for byte, the same messages for bad files, and a failed comparison as
quartic.ComparisonsFailed (the command's exit status 3)."""
import os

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


@pytest.mark.parametrize("flags", [dict(format="png,png"), dict(jobs="0"), dict(html="")])
def test_a_bad_flag_raises_the_commands_message(cli, tmp_path, starter, flags):
    message = refused(cli, tmp_path, [starter], **flags)
    prefix = "quartic-report run: "
    assert message.startswith(prefix)
    with pytest.raises(ValueError) as raised:
        quartic.run(starter, tmp_path / "py", flags.get("format"), jobs=flags.get("jobs"),
                    html=flags.get("html"))
    assert str(raised.value) == message[len(prefix) : -1]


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
