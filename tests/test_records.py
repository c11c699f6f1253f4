"""mechlti.records and 'mechlti identify': CSV and UFF round trips, malformed files."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from mechlti import records, sdof


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "mechlti", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"))


def write_uff(path, sets):
    import pyuff

    uff = pyuff.UFF(str(path))
    for func_type, x, y, name in sets:
        uff.write_sets(pyuff.prepare_58(
            func_type=func_type, rsp_node=1, rsp_dir=1, ref_node=1, ref_dir=1, data=y, x=x,
            id1=name, binary=0, ord_data_type=6 if np.iscomplexobj(y) else 4,
            abscissa_spacing=1, abscissa_spec_data_type=17, ordinate_spec_data_type=8,
            orddenom_spec_data_type=13, z_axis_spec_data_type=0), mode="add")


@pytest.fixture
def decay():
    t = np.linspace(0, 8, 1601)
    return t, 0.1 + sdof.free_response(2 * np.pi, 0.03, t, 1.0, 0.0)


def test_csv_round_trip_with_header_names_and_comments(tmp_path, decay):
    t, x = decay
    p = tmp_path / "decay.csv"
    with open(p, "w") as fh:
        fh.write("# a free decay\ntime,accel,disp\n")
        for a, b in zip(t, x, strict=True):
            fh.write(f"{float(a)!r},0.0,{float(b)!r}\n")
    tt, xx = records.read_time_record(p, time="time", signal="disp")
    np.testing.assert_array_equal(tt, t)
    np.testing.assert_array_equal(xx, x)
    tt, xx = records.read_time_record(p, time=0, signal=2)
    np.testing.assert_array_equal(xx, x)
    q = tmp_path / "plain.txt"  # no header, spaces
    np.savetxt(q, np.column_stack([t, x]))
    np.testing.assert_allclose(records.read_time_record(q)[1], x, rtol=1e-15)


def test_uff_round_trip(tmp_path, decay):
    t, x = decay
    w = np.linspace(1, 30, 200)
    H = 1 / (100 - w**2 + 2j * 0.05 * 10 * w)
    p = tmp_path / "meas.uff"
    write_uff(p, [(1, t, x, "decay"), (4, w, H, "frf")])
    tt, xx = records.read_time_record(p)
    np.testing.assert_allclose(xx, x, rtol=1e-10, atol=1e-12)
    ww, HH = records.read_frf(p)
    np.testing.assert_allclose(HH, H, rtol=1e-10)
    ww, HH = records.read_frf(p, record=1)
    assert HH.dtype.kind == "c"


@pytest.mark.parametrize(
    "content, call, match",
    [
        ("t,x\n0,1\n0.1,abc\n", lambda p: records.read_time_record(p),
         r"decay.csv, line 3: signal column 1 holds 'abc', not a number"),
        ("t,x\n0,1\n0.1\n", lambda p: records.read_time_record(p),
         r"decay.csv, line 3: no column 1 \(signal\); the line has 1 field"),
        ("t,x\n", lambda p: records.read_time_record(p), r"decay.csv: a header but no data"),
        ("", lambda p: records.read_time_record(p), r"decay.csv: no data"),
        ("t,x\n0,1\n", lambda p: records.read_time_record(p, signal="y"),
         r"decay.csv: no signal column named 'y'; the header has \['t', 'x'\]"),
        ("0,1\n1,2\n", lambda p: records.read_time_record(p, signal="x"),
         r"decay.csv: signal column 'x' is a name, but the file has no header"),
        ("0,1\n1,nan\n", lambda p: records.read_time_record(p),
         r"decay.csv: signal column holds a non-finite value"),
    ],
)
def test_malformed_csv(tmp_path, content, call, match):
    p = tmp_path / "decay.csv"
    p.write_text(content)
    with pytest.raises(ValueError, match=match):
        call(p)


def test_malformed_uff(tmp_path, decay):
    bad = tmp_path / "bad.uff"
    bad.write_text("    -1\n    58\nnot a real record\n")
    with pytest.raises(ValueError, match=r"bad.uff: (not a readable UFF file|holds no UFF "
                                         r"records)"):
        records.read_time_record(bad)
    p = tmp_path / "only_time.uff"
    write_uff(p, [(1, *decay, "decay")])
    with pytest.raises(ValueError, match=r"only_time.uff: no type-58 record of function type "
                                         r"\(4,\)"):
        records.read_frf(p)
    with pytest.raises(ValueError, match=r"only_time.uff: record 3 does not exist \(the file "
                                         r"has 1\)"):
        records.read_time_record(p, record=3)
    with pytest.raises(ValueError, match=r"missing.uff: no such file"):
        records.read_time_record(tmp_path / "missing.uff")


def test_cli_identify_decay(tmp_path, decay):
    t, x = decay
    p = tmp_path / "decay.csv"
    np.savetxt(p, np.column_stack([t, x]), delimiter=",", header="time,x", comments="")
    r = run("identify", "decay", str(p), "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["fit"]["damping_ratio"] == pytest.approx(0.03, rel=1e-6)
    assert data["decrement"]["damping_ratio"] == pytest.approx(0.03, rel=1e-3)
    png = tmp_path / "fit.png"
    r = run("identify", "decay", str(p), "--signal", "x", "--plot", str(png))
    assert r.returncode == 0, r.stderr
    assert "[fit]" in r.stdout and "natural frequency" in r.stdout
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_cli_identify_frf_uff(tmp_path):
    f = np.linspace(0.5, 4.0, 400)  # Hz
    w = 2 * np.pi * f
    H = 2j * w / ((2 * np.pi * 2) ** 2 - w**2 + 2j * 0.04 * (2 * np.pi * 2) * w)
    p = tmp_path / "frf.uff"
    write_uff(p, [(4, f, H, "mobility")])
    r = run("identify", "frf", str(p), "--kind", "mobility", "--hz", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    # UFF ASCII keeps about 8 significant digits, hence rel=1e-6
    assert data["fit"]["natural_frequency"] == pytest.approx(4 * np.pi, rel=1e-6)
    assert data["half_power"]["damping_ratio"] == pytest.approx(0.04, rel=1e-3)
    # --hz: the frequencies are read in Hz, and every rad/s output is given in Hz as well
    assert data["fit"]["natural_frequency_hz"] == pytest.approx(2.0, rel=1e-6)
    r = run("identify", "frf", str(p), "--kind", "mobility", "--hz")
    rows = dict(line.split("  ", 1) for line in r.stdout.splitlines() if "  " in line)
    nat = rows["natural frequency"].strip()
    assert nat.endswith("rad/s (2 Hz)"), nat
    r = run("identify", "frf", str(p), "--kind", "mobility")  # Hz only when asked for
    assert "Hz" not in r.stdout


def test_cli_identify_errors_leave_nothing(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("t,x\n0,1\n0.1,oops\n")
    out = tmp_path / "fig.png"
    r = run("identify", "decay", str(p), "--plot", str(out), cwd=tmp_path)
    assert r.returncode != 0 and r.stdout == "" and "Traceback" not in r.stderr
    assert r.stderr.count("\n") == 1
    assert "bad.csv, line 3: signal column 1 holds 'oops', not a number" in r.stderr
    assert sorted(os.listdir(tmp_path)) == ["bad.csv"]
    flat = tmp_path / "flat.csv"
    np.savetxt(flat, np.column_stack([np.linspace(0, 1, 50), np.ones(50)]), delimiter=",")
    r = run("identify", "decay", str(flat))
    assert r.returncode != 0
    assert r.stderr == "mechlti: error: x is constant: there is no response to identify\n"


@pytest.mark.parametrize("claimed", [3000, 10])
def test_uff_header_that_disagrees_with_its_data_is_refused(tmp_path, decay, claimed):
    p = tmp_path / "edited.uff"
    write_uff(p, [(1, *decay, "decay")])
    lines = p.read_text().splitlines(keepends=True)
    i = next(k for k, line in enumerate(lines) if line.split()[:2] == ["4", "1601"])
    lines[i] = lines[i].replace("      1601", f"{claimed:>10d}", 1)
    p.write_text("".join(lines))
    with pytest.raises(ValueError, match=r"edited.uff: (record 0's header says "
                                         rf"{claimed} points but it holds 1601 values|not a "
                                         r"readable UFF file)"):
        records.read_time_record(p)



def test_write_frf_round_trips_through_uff_exactly(tmp_path):
    w = np.linspace(1.0, 100.0, 300)
    H = 1 / (2500 - w**2 + 10j * w)
    path = tmp_path / "frf.uff"
    records.write_frf(path, w, np.column_stack([H, 2 * H]), kind="mobility")
    f, h = records.read_frf(path)
    np.testing.assert_allclose(2 * np.pi * f, w, rtol=1e-15)
    np.testing.assert_array_equal(h, H)  # binary double precision
    _, h2 = records.read_frf(path, record=1)
    np.testing.assert_array_equal(h2, 2 * H)
    with pytest.raises(ValueError, match="must be finite"):
        records.write_frf(tmp_path / "nan.uff", w, np.where(w > 50, np.nan, H))
    assert not (tmp_path / "nan.uff").exists()
    with pytest.raises(ValueError, match="must end in .uff or .unv"):
        records.write_frf(tmp_path / "frf.csv", w, H)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frf.uff"]  # no temporary left


def test_cli_identify_frf_from_a_time_record_with_several_modes(tmp_path):
    from mechlti import MultiDofSystem, discrete

    system = MultiDofSystem(np.diag([1.0, 1.0]), 0.2 * np.eye(2),
                            [[200.0, -100.0], [-100.0, 200.0]], input_matrix=[1.0, 0.0])
    T, N = 0.01, 2**16
    u = np.random.default_rng(11).standard_normal(N)
    y = discrete.simulate(system, T, u).outputs[0]
    path = tmp_path / "test.csv"
    np.savetxt(path, np.column_stack([np.arange(N) * T, u, y]), delimiter=",",
               header="t,force,x1", comments="")
    uff, png = tmp_path / "est.uff", tmp_path / "stab.png"
    r = run("identify", "frf", str(path), "--force", "force", "--response", "x1", "--modes",
            "2", "--segment", "4096", "--json", "--write-uff", str(uff), "--plot", str(png))
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    wn = np.sqrt([100.0, 300.0])
    np.testing.assert_allclose(data["modes"]["natural_frequencies"], wn, rtol=2e-3)
    assert data["estimate"]["estimator"] == "H1" and data["estimate"]["averages"] == 31
    f, H = records.read_frf(uff)
    assert f.size == 2048 and np.iscomplexobj(H)
    assert png.read_bytes()[:4] == b"\x89PNG"
    # half of a time record is a usage error; a bad target writes nothing
    r = run("identify", "frf", str(path), "--force", "force")
    assert r.returncode == 2 and "needs both --force and --response" in r.stderr
    r = run("identify", "frf", str(path), "--force", "force", "--response", "x1",
            "--write-uff", str(tmp_path / "x.txt"))
    assert r.returncode == 1 and "--write-uff must name a .uff" in r.stderr
    assert not (tmp_path / "x.txt").exists()
