# GRANULAR_WET (GPL-2.0): the report's figures show what their pages say they show, read from the
# figure objects the report draws from the committed results: error bars where the text draws a trend,
# the paper's excess as a rise from I = 3e-3 (not a constant), the h_min = 0.005 checks, the defaults
# beside the controller's variants, and error-against-cost curves labelled directly (no legend over the
# panels, no colour repeated within a panel).
import os

import numpy as np
import pytest

from granular_wet import campaign, paperdata, plots

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FC = os.path.join(ROOT, "examples", "flow_curves")
RESULTS = os.path.join(FC, "results")


@pytest.fixture
def drawn(monkeypatch):
    """The figures the report saves, kept open for inspection."""
    figs = []

    def keep(fig, path):
        figs.append(fig)
        return path
    monkeypatch.setattr(plots, "_save", keep)
    return figs


def test_excess_band_rises_from_zero_to_the_paper_maximum():
    plt = plots._plt()
    fig, ax = plt.subplots()
    I = np.array([0.001, 0.003, 0.01, 0.03, 0.1])
    mu = np.array([0.34, 0.345, 0.342, 0.352, 0.396])
    band = plots.excess_band(ax, I, mu, 0.30, "C0")
    top = ax.lines[-1].get_ydata()
    x = ax.lines[-1].get_xdata()
    assert x[0] == pytest.approx(paperdata.INERTIAL_FROM) and x[-1] == pytest.approx(0.1)
    assert top[0] == pytest.approx(np.interp(np.log(3e-3), np.log(I), mu), rel=1e-3)  # no excess at I = 3e-3
    assert top[-1] == pytest.approx(1.30 * 0.396)  # the paper's maximum at the largest I
    assert np.all(np.diff(top / np.exp(np.interp(np.log(x), np.log(I), np.log(mu)))) > 0)  # a rise, not a step
    assert band is not None
    assert plots.excess_band(ax, [0.001, 0.002], [0.3, 0.3], 0.3, "C0") is None  # nothing above 3e-3
    plt.close(fig)


def test_flow_curves_figure_has_the_excess_bands(drawn):
    rows, _ = campaign.load(os.path.join(FC, "campaign.json"), os.path.join(RESULTS, "campaign"))
    campaign.figure_flow_curves(rows, "x.png")
    ax = drawn[0].axes[0]
    labels = [c.get_label() for c in ax.collections]
    for ps, ex in paperdata.INERTIAL_EXCESS.items():
        assert any("P* = %g" % ps in l and "+%.0f %%" % (100 * ex) in l for l in labels), labels


def test_viscosity_figure(drawn):
    rows, _ = campaign.study_rows(os.path.join(FC, "viscosity.json"), os.path.join(RESULTS, "viscosity"),
                                  os.path.join(FC, "campaign.json"), os.path.join(RESULTS, "campaign"))
    hmin = [r for r in rows if r["variant"] == "visc_hmin0.005"]
    assert len(hmin) == 2  # the committed checks of the cut-off
    campaign.figure_viscosity(rows, "x.png")
    a1, a2, a3 = drawn[0].axes[:3]
    # the checks of the cut-off, drawn at their I in both flow-curve panels and in the rise panel
    for ax in (a1, a2):
        marks = [c for c in ax.containers if "h_{min}" in c.get_label()]
        assert sum(len(c.lines[0].get_xdata()) for c in marks) == len(hmin)
    assert len(campaign.viscous_rise(rows, "visc_hmin0.005")) == len(hmin)
    assert any("h_{min}" in c.get_label() for c in a3.containers)
    # the paper's simulation and experiment: two marks, named in the legend
    legend = [t.get_text() for t in a1.get_legend().get_texts()]
    assert any("simulation" in t for t in legend) and any("experiment" in t for t in legend)
    # the paper's excess: a range up to its maximum over the J above I = 3e-3, not a line at every J
    bands = [c for c in a3.collections if "up to" in c.get_label()]
    assert len(bands) == len(paperdata.INERTIAL_EXCESS)
    for b in bands:
        xs = b.get_paths()[0].vertices[:, 0]
        assert xs.min() > 0.9 * paperdata.INERTIAL_FROM  # starts at J of I = 3e-3, eta* >= 1
    assert not any(line.get_xdata().size == 2 and np.ptp(line.get_ydata()) == 0 and line.get_xdata()[0] <= a3.get_xlim()[0]
                   for line in a3.lines)  # no horizontal line across the whole panel


@pytest.fixture(scope="module")
def cost_items():
    items, _ = campaign.error_cost_rows(os.path.join(FC, "campaign.json"), os.path.join(RESULTS, "campaign"))
    return items


def test_error_cost_figure_is_labelled_directly(drawn, cost_items):
    campaign.figure_error_cost(cost_items, "x.png")
    fig = drawn[0]
    assert all(ax.get_legend() is None for ax in fig.axes)
    assert len(fig.axes) == 2 * len({campaign._cost_panel_key(i) for i in cost_items})
    for ax in fig.axes:
        labels = [t.get_text() for t in ax.texts]
        curves = [l for l in ax.lines if l.get_linestyle() not in (":", "None")]
        assert len(labels) == len(curves) and len(set(labels)) == len(labels)  # one label per curve
        assert len({(l.get_color(), l.get_linestyle()) for l in curves}) == len(curves)  # none alike
    assert sum(len(ax.texts) for ax in fig.axes) == 2 * len(cost_items)


def test_controller_figure_has_the_defaults(drawn):
    items, _ = campaign.error_cost_rows(os.path.join(FC, "controller.json"), os.path.join(RESULTS, "controller"))
    tags = campaign.beside_tags(os.path.join(FC, "controller.json"))
    assert tags  # the defaults the variants are compared with
    items += campaign.error_cost_rows(os.path.join(FC, "campaign.json"), os.path.join(RESULTS, "campaign"), tags=tags)[0]
    campaign.figure_error_cost(items, "x.png")
    labels = [t.get_text() for ax in drawn[0].axes for t in ax.texts]
    assert sum(l.endswith(" default") for l in labels) == 2 * len(tags)


def test_n_figure_has_error_bars(drawn):
    items, _ = campaign.error_cost_rows(os.path.join(FC, "errorcost.json"), os.path.join(RESULTS, "errorcost"))
    tags = campaign.beside_tags(os.path.join(FC, "errorcost.json"))
    items += campaign.error_cost_rows(os.path.join(FC, "campaign.json"), os.path.join(RESULTS, "campaign"), tags=tags)[0]
    campaign.figure_n_dependence(items, "x.png")
    a0, a1 = drawn[0].axes[:2]
    for ax in (a0, a1):
        bars = [c for c in ax.containers if c.has_yerr]
        assert bars
        for c in bars:
            seg = c.lines[2][0].get_segments()
            assert all(s[1][1] > s[0][1] for s in seg)  # a bar of nonzero length at every point
    for it in items:
        assert 0 < it["mu_tau_err_strain"] < it["mu_tau_strain"]
        assert 0 < it["mu_error_error"] < it["mu"][1][-1]
