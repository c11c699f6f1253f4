"""mechlti.plotting: figures draw the library's numbers, take ax/axes, return their artists."""

import numpy as np
import pytest

from mechlti import SecondOrderSystem, harmonic, instruments, plotting, sdof


def test_time_responses_draw_the_closed_forms():
    s = SecondOrderSystem(1.0, 0.3, 9.0)
    t = np.linspace(0, 5, 101)
    lines = plotting.plot_time_responses(s, t, x0=0.5, v0=-1.0)
    np.testing.assert_array_equal(lines["free"].get_ydata(), s.free_response(t, 0.5, -1.0))
    np.testing.assert_array_equal(lines["step"].get_ydata(), s.step_response(t))
    axes = plotting.new_axes(3)
    again = plotting.plot_time_responses(s, t, axes=axes)
    assert again["impulse"].axes is axes[1]
    with pytest.raises(ValueError, match=r"axes must hold three Axes"):
        plotting.plot_time_responses(s, t, axes=axes[:2])


def test_unit_family():
    t = np.linspace(0, 2, 50)
    lines = plotting.plot_unit_family("doublet", 2.0, [0.1, 2.0], t)
    np.testing.assert_array_equal(lines[1].get_ydata(), sdof.doublet_response(2.0, 2.0, t))


@pytest.mark.parametrize("kind, power", [("displacement", 0), ("velocity meter", 1),
                                         ("seismograph", 2), ("transmissibility", None)])
def test_magnification_family(kind, power):
    r = np.logspace(-1, 1, 21)
    lines = plotting.plot_magnification_family(kind, (0.1, 0.5), r)
    assert len(lines["magnitude"]) == 2 and len(lines["phase"]) == 2
    y = lines["magnitude"][1].get_ydata()
    if power is None:
        np.testing.assert_allclose(y, harmonic.transmissibility(r, 0.5), rtol=1e-15)
    else:
        np.testing.assert_allclose(y, r**power * harmonic.magnification_factor(r, 0.5),
                                   rtol=1e-15)
    db = plotting.plot_magnification_family(kind, (0.5,), r, db=True)
    np.testing.assert_allclose(db["magnitude"][0].get_ydata(), 20 * np.log10(y), rtol=1e-13)
    with pytest.raises(ValueError, match=r"kind must be one of"):
        plotting.plot_magnification_family("force", (0.1,), r)


def test_design_plots():
    d = instruments.design_accelerometer(100.0, 0.02)
    out = plotting.plot_design(d)
    assert out["magnitude"].get_ydata().max() == pytest.approx(1.02, rel=1e-6)
    iso = instruments.design_isolator(100.0, 0.1, 5.0)
    out = plotting.plot_design(iso)
    assert out["marks"][0].get_ydata()[0] == pytest.approx(0.1)
    with pytest.raises(TypeError, match=r"design must be an InstrumentDesign or IsolatorDesign"):
        plotting.plot_design("accelerometer")


def test_save_figure_is_atomic(tmp_path):
    lines = plotting.plot_unit_family("step", 1.0, [0.5], [0, 1, 2])
    target = tmp_path / "f.png"
    plotting.save_figure(lines[0].figure, target)
    assert target.read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(FileNotFoundError):
        plotting.save_figure(lines[0].figure, tmp_path / "missing" / "f.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png"]


def test_mode_shapes_and_frf_matrix_draw_the_numbers():
    from mechlti import MultiDofSystem, modal

    K = 100.0 * (2 * np.eye(5) - np.eye(5, k=1) - np.eye(5, k=-1))
    s = MultiDofSystem(np.eye(5), modal.modal_damping(np.eye(5), K, 0.02), K)
    modes = s.modes()
    lines = plotting.plot_mode_shapes(modes, count=3, coordinates=list("abcde"))
    assert len(lines) == 3
    np.testing.assert_array_equal(lines[1].get_ydata(), modes.shapes[:, 1])
    assert "rad/s" in lines[0].get_label()
    w = np.linspace(1.0, 25.0, 50)
    H = s.frf(w)
    drawn = plotting.plot_frf_matrix(w, H, [(0, 0), (4, 0)])
    np.testing.assert_array_equal(drawn["magnitude"][1].get_ydata(), np.abs(H[:, 4, 0]))
    axes = plotting.new_axes(2)
    again = plotting.plot_frf_matrix(w, H, axes=axes)
    assert again["phase"][0].axes is axes[1] and len(again["magnitude"]) == 4
    with pytest.raises(ValueError, match=r"count must be a whole number in \[1, 5\]; got 9"):
        plotting.plot_mode_shapes(modes, count=9)
    with pytest.raises(ValueError, match=r"entries must index outputs in \[0, 5\)"):
        plotting.plot_frf_matrix(w, H, [(5, 0)])
    with pytest.raises(ValueError, match=r"frf must have shape"):
        plotting.plot_frf_matrix(w, H[:, 0])


def _rendered(fig):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()  # constrained layout places everything at draw time
    return canvas.get_renderer()


def test_titles_fit_and_legends_leave_the_curves_alone():
    # the landing-gear study of Ex. 2.3.2 has a long parameter line: it must not be cut off
    lines = plotting.plot_time_responses(SecondOrderSystem(101937.0, 610751.0, 4.93913e6))
    fig = lines["free"].figure
    box = fig._suptitle.get_window_extent(_rendered(fig))
    assert 0 <= box.x0 and box.x1 <= fig.bbox.width and box.y1 <= fig.bbox.height
    for kind, unit in (("impulse", "[s]"), ("step", "[s²]"), ("ramp", "[s³]"), ("doublet", "[-]")):
        (line, *_) = plotting.plot_unit_family(kind, 2 * np.pi, (0.01, 0.1, 0.8),
                                               np.linspace(0, 3, 301))
        ax, fig = line.axes, line.figure
        assert ax.get_ylabel().endswith(unit)
        r = _rendered(fig)
        legend, data = ax.get_legend().get_window_extent(r), ax.get_window_extent(r)
        assert legend.x0 >= data.x1 and legend.x1 <= fig.bbox.width  # beside, and inside the figure


def test_stabilisation_diagram_draws_its_poles():
    from mechlti import identify

    w = np.linspace(50.0, 150.0, 801)
    H = 1 / (80.0**2 - w**2 + 1.6j * w) + 1 / (120.0**2 - w**2 + 4.8j * w)
    d = identify.stabilisation_diagram(w, H, max_order=20)
    fit = identify.fit_modes(w, H, 2)
    art = plotting.plot_stabilisation(d, w, H, fit=fit)
    stable = d.stable
    np.testing.assert_array_equal(art["stable"].get_offsets()[:, 0],
                                  d.natural_frequencies[stable])
    total = sum(len(art[k].get_offsets()) for k in ("new", "frequency", "stable"))
    assert total == d.orders.size
    assert [line.get_xdata()[0] for line in art["modes"]] == pytest.approx(
        fit.natural_frequencies.tolist())
    np.testing.assert_allclose(art["frf"].get_ydata(), np.abs(H))
