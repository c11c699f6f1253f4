"""The mechlti command line, run as a user runs it (in a subprocess)."""

import json
import math
import os
import shutil
import subprocess
import sys

import pytest

from mechlti import __version__


def run(*args, cwd=None):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "mechlti", *args], capture_output=True,
                          text=True, cwd=cwd, env=env, timeout=300)


def test_version_and_help():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"mechlti {__version__}"
    r = run("--help")
    assert r.returncode == 0 and "tour" in r.stdout and "sdof" in r.stdout
    r = run("sdof", "--help")
    assert r.returncode == 0 and "--stiffness" in r.stdout


def test_console_script_is_installed():
    # pip puts the script beside the interpreter that installed the package
    exe = shutil.which("mechlti", path=os.pathsep.join([os.path.dirname(sys.executable),
                                                         os.environ.get("PATH", "")]))
    if exe is None:
        pytest.fail("the mechlti console script is not on PATH: install the package first")
    r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and __version__ in r.stdout


def test_sdof_text_output():
    r = run("sdof", "--mass", "1", "--damping", "0.4", "--stiffness", "4")
    assert r.returncode == 0, r.stderr
    lines = dict(line.split("  ", 1) for line in r.stdout.splitlines())
    values = {k.strip(): v.strip() for k, v in lines.items()}
    assert values["natural frequency"] == "2 rad/s"
    assert values["damping ratio"] == "0.1"
    assert values["regime"] == "underdamped"
    assert values["logarithmic decrement"] == "0.631484"
    assert values["step: overshoot"] == "72.9248 %"


def test_sdof_json_and_overdamped():
    r = run("sdof", "--mass", "1", "--damping", "5", "--stiffness", "1", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["regime"] == "overdamped"
    assert data["damping_ratio"] == 2.5
    assert math.isnan(data["damped_frequency"])  # no damped frequency: NaN round-trips
    assert data["logarithmic_decrement"] == math.inf
    assert data["step"]["peak_time"] == math.inf and data["step"]["overshoot"] == 0.0
    assert '"logarithmic_decrement": Infinity' in r.stdout


def test_sdof_plot_writes_png(tmp_path):
    target = tmp_path / "resp.png"
    r = run("sdof", "--mass", "2", "--damping", "1", "--stiffness", "30", "--plot", str(target))
    assert r.returncode == 0, r.stderr
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(os.listdir(tmp_path)) == ["resp.png"]  # no temporary file left behind


@pytest.mark.parametrize(
    "args, message",
    [
        (["sdof", "--mass", "-1", "--damping", "0", "--stiffness", "1"],
         "mechlti: error: mass must be finite and > 0; got -1.0"),
        (["sdof", "--mass", "1", "--damping", "nan", "--stiffness", "1"],
         "mechlti: error: damping must be finite and >= 0; got nan"),
        (["sdof", "--mass", "one", "--damping", "0", "--stiffness", "1"],
         "mechlti: error: argument --mass: invalid float value: 'one' (see 'mechlti --help')"),
        (["sdof", "--mass", "1"],
         "mechlti: error: the following arguments are required: --damping, --stiffness "
         "(see 'mechlti --help')"),
        (["frobnicate"], "mechlti: error: argument COMMAND: invalid choice: 'frobnicate'"),
        (["sdof", "--mass", "1", "--damping", "0", "--stiffness", "1", "--plot", "out.pdf"],
         "mechlti: error: --plot must name a .png file; got 'out.pdf'"),
    ],
)
def test_bad_arguments_one_line_no_traceback(args, message, tmp_path):
    r = run(*args, cwd=tmp_path)
    assert r.returncode != 0
    assert r.stdout == ""
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith(message)
    assert os.listdir(tmp_path) == []  # nothing written


def test_plot_into_missing_folder_leaves_nothing(tmp_path):
    target = tmp_path / "nowhere" / "x.png"
    r = run("sdof", "--mass", "1", "--damping", "0", "--stiffness", "1", "--plot", str(target),
            cwd=tmp_path)
    assert r.returncode != 0 and "does not exist" in r.stderr and r.stderr.count("\n") == 1
    assert os.listdir(tmp_path) == []


def test_tour_prints_study_and_writes_figures(tmp_path):
    r = run("tour", "--output-dir", "figs", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "landing-gear design (Angeles, Ex. 2.3.2)" in r.stdout
    assert "6636" in r.stdout  # the peak ground force in kN
    files = sorted(os.listdir(tmp_path / "figs"))
    assert files == sorted(["landing_gear_touchdown.png", "landing_gear_responses.png",
                            "fig_2_22_impulse.png", "fig_2_31_doublet.png",
                            "fig_2_32_step.png", "fig_2_38_magnification.png",
                            "fig_2_40_transmissibility.png", "fig_2_43_velocity_meter.png",
                            "fig_2_45_seismograph.png", "accelerometer_design.png",
                            "isolator_design.png"])
    assert "accelerometer: zeta = 0.63362" in r.stdout
    for name in files:
        assert (tmp_path / "figs" / name).read_bytes()[:4] == b"\x89PNG"


def test_design_accelerometer_text_and_plot(tmp_path):
    target = tmp_path / "acc.png"
    r = run("design", "accelerometer", "--max-frequency", "1000", "--hz", "--amplitude-error",
            "0.02", "--mass", "0.01", "--plot", str(target))
    assert r.returncode == 0, r.stderr
    values = {k.strip(): v.strip() for k, v in (line.split("  ", 1) for line in
                                                r.stdout.splitlines())}
    assert values["damping ratio"] == "0.633618"
    assert values["worst amplitude error"] == "0.02"
    # frequencies typed in Hz come back in Hz as well as in rad/s
    assert values["usable band"].startswith("0 rad/s (0 Hz) to 6283.19 rad/s (1000 Hz)")
    assert values["natural frequency"].endswith(" Hz)")
    assert target.read_bytes()[:4] == b"\x89PNG"


def test_design_json_kinds():
    import math

    r = run("design", "isolator", "--excitation-frequency", "30", "--hz",
            "--max-transmissibility", "0.1", "--mass", "50", "--json")
    data = json.loads(r.stdout)
    assert r.returncode == 0 and data["transmissibility"] == pytest.approx(0.1)
    assert data["excitation_frequency"] == pytest.approx(60 * math.pi)
    assert data["excitation_frequency_hz"] == pytest.approx(30.0, rel=1e-15)
    assert data["natural_frequency_hz"] == pytest.approx(data["natural_frequency"] / (2 * math.pi))
    r = run("design", "seismograph", "--min-frequency", "2", "--amplitude-error", "0.05",
            "--json")
    data = json.loads(r.stdout)
    assert data["band"]["high"] == math.inf and data["band"]["low"] == pytest.approx(2.0)
    r = run("design", "velocity-meter", "--min-frequency", "2", "--max-frequency", "200",
            "--amplitude-error", "0.1", "--phase-error-deg", "30", "--json")
    data = json.loads(r.stdout)
    assert data["phase_error"] == pytest.approx(math.radians(30))
    assert data["worst_phase_error"] <= math.radians(30) * (1 + 1e-9)


@pytest.mark.parametrize(
    "args, message",
    [
        (["design", "velocity-meter", "--min-frequency", "10", "--max-frequency", "5",
          "--amplitude-error", "0.1"],
         "mechlti: error: max_frequency must be > min_frequency; got 5.0 <= 10.0"),
        (["design", "accelerometer", "--max-frequency", "10", "--amplitude-error", "2"],
         "mechlti: error: amplitude_error must be in (0, 1); got 2.0"),
        (["design"], "mechlti: error: the following arguments are required: KIND"),
        (["design", "isolator", "--excitation-frequency", "10", "--max-transmissibility", "0.1"],
         "mechlti: error: the following arguments are required: --mass"),
    ],
)
def test_design_bad_arguments(args, message, tmp_path):
    r = run(*args, cwd=tmp_path)
    assert r.returncode != 0 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and r.stderr.startswith(message)
    assert os.listdir(tmp_path) == []


def _chain_files(folder):
    import numpy as np

    K = 100.0 * (2 * np.eye(4) - np.eye(4, k=1) - np.eye(4, k=-1))
    np.savez(folder / "chain.npz", M=np.eye(4), K=K, C=0.02 * K)
    np.savetxt(folder / "M.csv", np.eye(4), delimiter=",")
    np.savetxt(folder / "K.csv", K, delimiter=",")
    return K


def test_modes_from_npz_and_csv(tmp_path):
    import numpy as np

    _chain_files(tmp_path)
    r = run("modes", str(tmp_path / "chain.npz"))
    assert r.returncode == 0, r.stderr
    rows = [line.split() for line in r.stdout.splitlines() if line[:1].isdigit()]
    freqs = [float(row[1]) for row in rows]
    exact = 20 * np.sin(np.arange(1, 5) * np.pi / 10)  # 2 sqrt(k/m) sin(j pi / (2 (n + 1)))
    np.testing.assert_allclose(freqs, exact, rtol=5e-6)  # six printed digits
    assert "classically damped  True" in r.stdout
    target = tmp_path / "shapes.png"
    r = run("modes", "--mass", str(tmp_path / "M.csv"), "--stiffness", str(tmp_path / "K.csv"),
            "--json", "--plot", str(target))
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    np.testing.assert_allclose(data["natural_frequencies"], exact, rtol=1e-13)
    assert data["kinds"] == ["elastic"] * 4 and target.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("args, message", [
    (["modes"], "mechlti: error: give FILE.npz, or both --mass and --stiffness"),
    (["modes", "M.csv"], "mechlti: error: FILE must be a .npz file; got 'M.csv'"),
    (["modes", "chain.npz", "--mass", "M.csv"],
     "mechlti: error: give either FILE.npz or --mass/--stiffness/--damping, not both"),
    (["modes", "--mass", "M.csv", "--stiffness", "bad.csv"],
     "mechlti: error: --stiffness file 'bad.csv' is not a CSV matrix of numbers"),
    (["modes", "--mass", "K.csv", "--stiffness", "M.csv", "--damping", "M3.csv"],
     "mechlti: error: damping must be 4 x 4, the size of mass; got shape (3, 3)"),
])
def test_modes_bad_input(args, message, tmp_path):
    import numpy as np

    _chain_files(tmp_path)
    (tmp_path / "bad.csv").write_text("1,2\nthree,4\n")
    np.savetxt(tmp_path / "M3.csv", np.eye(3), delimiter=",")
    before = sorted(os.listdir(tmp_path))
    r = run(*args, cwd=tmp_path)
    assert r.returncode != 0 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and r.stderr.startswith(message), r.stderr
    assert sorted(os.listdir(tmp_path)) == before


def test_a_closed_pipe_is_not_an_error(tmp_path):
    import numpy as np

    n = 300
    K = 100.0 * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    np.savez(tmp_path / "big.npz", M=np.eye(n), K=K)  # its JSON is about 2 MB
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.Popen([sys.executable, "-m", "mechlti", "modes", str(tmp_path / "big.npz"),
                          "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    p.stdout.read(100)
    p.stdout.close()  # as head does
    _, err = p.communicate(timeout=120)
    assert p.returncode == 0 and err == b""


@pytest.mark.parametrize("args, message", [
    (["design", "velocity-meter", "--min-frequency", "2", "--max-frequency", "200",
      "--amplitude-error", "0.1", "--phase-error-deg", "-5"],
     "mechlti: error: --phase-error-deg must be in (0, 90) degrees; got -5.0"),
    (["identify", "decay", "."], "mechlti: error: .: a directory, not a file"),
    (["identify", "decay", "missing.csv"], "mechlti: error: missing.csv: no such file"),
    (["identify", "decay", "latin.csv"],
     "mechlti: error: latin.csv: not UTF-8 text (byte 0xe9 at offset"),
    (["identify", "decay", "nul.csv"],
     "mechlti: error: nul.csv: line 2 holds NUL bytes: a binary file, not CSV text"),
])
def test_file_and_unit_errors_say_what_the_user_gave(args, message, tmp_path):
    (tmp_path / "latin.csv").write_bytes("t,d\xe9placement\n0,1\n1,2\n".encode("latin-1"))
    (tmp_path / "nul.csv").write_bytes(b"t,x\n0,\x001\n1,2\n")
    before = sorted(os.listdir(tmp_path))
    r = run(*args, cwd=tmp_path)
    assert r.returncode != 0 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and r.stderr.startswith(message), r.stderr
    assert sorted(os.listdir(tmp_path)) == before


def test_identify_help_says_the_csv_layout():
    r = run("identify", "--help")
    assert r.returncode == 0 and "0-based index or header name" in r.stdout
    assert "Infinity" in run("sdof", "--help").stdout


def test_identify_strict_exits_3_on_a_doubtful_fit(tmp_path):
    import numpy as np

    rng = np.random.default_rng(0)
    t = np.linspace(0, 10, 2000)
    np.savetxt(tmp_path / "noise.csv", np.column_stack([t, rng.standard_normal(t.size)]),
               delimiter=",")
    r = run("identify", "decay", "noise.csv", cwd=tmp_path)
    assert r.returncode == 0 and "mechlti: warning: fit_free_decay: the closed form explains" \
        in r.stderr
    assert "quality" in r.stdout
    r = run("identify", "decay", "noise.csv", "--strict", cwd=tmp_path)
    assert r.returncode == 3 and "mechlti: warning:" in r.stderr
