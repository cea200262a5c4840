"""The measured tables' provenance (yielding.provenance) and the page made from them
(yielding.measurements): stale marks, atomic writes, every reference table listed."""

import datetime
import os
import platform
import shlex
import sys

import pandas as pd
import pytest

from yielding import io, measurements, provenance, sources, tables


def table(name: str = "x") -> pd.DataFrame:
    return pd.DataFrame({"L": [16, 32], "sigma_c": [0.8116, 0.81], "sigma_c_err": [1e-4, 1e-4], "name": name})


def section(page: str, title: str) -> str:
    """The text of the page's section headed ``title``, up to the next."""
    return page.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_a_model_s_sources_come_from_the_package_layout():
    """epm: its package and the modules it imports (eshelby), not PT's; pt: noise, not eshelby."""
    epm = {str(p.relative_to(provenance.PACKAGE)) for p in provenance.source_files("epm")}
    pt = {str(p.relative_to(provenance.PACKAGE)) for p in provenance.source_files("pt")}
    assert {"models/epm/__init__.py", "models/epm/loop.py", "eshelby.py", "noise.py"} <= epm
    assert "models/pt.py" not in epm
    assert {"models/pt.py", "models/ou_cell.py", "noise.py"} <= pt and "eshelby.py" not in pt
    assert provenance.source_digest("pt") != provenance.source_digest("epm")
    with pytest.raises(KeyError):
        provenance.source_files("no_such_model")


def test_the_stale_mark_follows_the_digest_of_a_table_s_models(tmp_path, monkeypatch):
    """A table is stale once a model it depends on changes, and only then; also when it
    recorded another digest than the current one."""
    ref = tmp_path / "reference"
    provenance.write_table(table(), ref / "bench_pt.parquet", depends=("pt",))
    provenance.write_table(table(), ref / "bench_hamiltonian.parquet", depends=("hamiltonian",))
    page = measurements.page(ref)
    assert "**stale**" not in page
    digest = provenance.source_digest
    monkeypatch.setattr(provenance, "source_digest", lambda name: "0" * 16 if name == "pt" else digest(name))
    page = measurements.page(ref)
    assert "**stale**: the sources of pt changed" in section(page, "Speed of the PT step")
    assert "**stale**" not in section(page, "Speed of the Hamiltonian step")
    monkeypatch.undo()

    old = table()
    old.attrs["provenance"] = provenance.provenance(("epm",)) | {"sources": {"epm": "f" * 16}}
    io.write_parquet(old, ref / "epm_instantaneous_size.parquet")
    page = measurements.page(ref)
    assert "**stale**" in section(page, "Instantaneous EPM: sigma_c against L")
    assert "**stale**" not in section(page, "Speed of the PT step")
    assert provenance.stale(old.attrs["provenance"]) == ["epm"]


def test_a_table_carries_its_provenance(tmp_path):
    """Commit, the package's and each model's digest, host, UTC date, command and load average,
    read back by pandas and without reading the table."""
    path = provenance.write_table(table(), tmp_path / "t.parquet", depends=("pt", "epm"))
    back = pd.read_parquet(path)
    pd.testing.assert_frame_equal(back, table())
    prov = back.attrs["provenance"]
    assert prov == provenance.read_provenance(path)
    head = os.popen(f"git -C {provenance.PACKAGE} rev-parse HEAD").read().strip()
    assert prov["commit"].removesuffix("-dirty") == head and len(head) == 40
    assert prov["yielding_source"] == sources.digest()[:16]
    assert prov["sources"] == {"pt": provenance.source_digest("pt"), "epm": provenance.source_digest("epm")}
    assert prov["host"] == platform.node()
    made = datetime.datetime.fromisoformat(prov["created_utc"])
    assert made.utcoffset() == datetime.timedelta(0)
    assert abs(datetime.datetime.now(datetime.UTC) - made) < datetime.timedelta(minutes=5)
    assert prov["command"] == shlex.join(sys.argv)
    assert len(prov["load_average"]) == 3


def test_a_failed_write_leaves_no_file(tmp_path, monkeypatch):
    """The write goes to a temporary name, renamed when whole: a failing to_parquet leaves the
    old file as it was and nothing else."""
    path = provenance.write_table(table("old"), tmp_path / "t.parquet")
    before = path.read_bytes()

    def half_then_fail(self, target, *args, **kwargs):
        open(target, "wb").write(b"PAR1 half")
        raise OSError("disk full")

    monkeypatch.setattr(pd.DataFrame, "to_parquet", half_then_fail)
    with pytest.raises(OSError, match="disk full"):
        provenance.write_table(table("new"), tmp_path / "t.parquet")
    with pytest.raises(OSError, match="disk full"):
        provenance.write_table(table("new"), tmp_path / "u.parquet")
    assert [p.name for p in tmp_path.iterdir()] == ["t.parquet"]
    assert path.read_bytes() == before


def test_the_page_lists_every_reference_table_with_its_commit_and_command(tmp_path, monkeypatch):
    """Known and unknown tables alike, each with its path, commit and command; a missing one
    with the command that makes it; a results table wins over the reference only when newer."""
    ref, results = tmp_path / "reference", tmp_path / "results"
    monkeypatch.setattr(sys, "argv", ["benchmarks/epm_instantaneous.py", "--study", "size"])
    provenance.write_table(table(), ref / "epm_instantaneous_size.parquet", depends=("epm",))
    monkeypatch.setattr(sys, "argv", ["benchmarks/something_new.py", "--fast"])
    provenance.write_table(table(), ref / "something_new.parquet")
    unrecorded = table()
    unrecorded.to_parquet(ref / "accuracy.parquet")
    monkeypatch.undo()
    out = tmp_path / "docs" / "measurements.md"
    measurements.write_page(out, ref)
    page = out.read_text()
    commit = provenance.commit()
    commands = {
        "epm_instantaneous_size": "python benchmarks/epm_instantaneous.py --study size",
        "something_new": "python benchmarks/something_new.py --fast",
    }
    for name, command in commands.items():
        text = section(page, tables.title(name))
        assert f"From `{ref / name}.parquet`, made " in text
        assert f"at commit `{commit}`" in text and f"by `{command}`" in text
    assert f"From `{ref / 'accuracy.parquet'}`; no provenance recorded" in page
    assert "No table yet (`bench_pt.parquet`): `python benchmarks/bench_pt.py`" in page
    assert "No table yet (`calibrate_errors.parquet`), so no picture" in page
    assert (out.parent / "measurements" / "epm_instantaneous_size.png").stat().st_size > 1000
    assert "![Instantaneous EPM: sigma_c against L](measurements/epm_instantaneous_size.png)" in page

    older = table()
    older.attrs["provenance"] = provenance.provenance() | {"created_utc": "2000-01-01T00:00:00+00:00"}
    io.write_parquet(older, results / "benchmarks" / "epm_instantaneous_size.parquet")
    provenance.write_table(table(), results / "benchmarks" / "bench_pt.parquet")
    found = measurements.find_tables(ref, results)
    assert found["epm_instantaneous_size"] == ref / "epm_instantaneous_size.parquet"
    assert found["bench_pt"] == results / "benchmarks" / "bench_pt.parquet"
