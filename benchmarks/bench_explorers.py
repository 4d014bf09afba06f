"""Redraw of the two widget explorers: moving the artists in place vs a new figure.

A slider move of an explorer costs the model plus one redraw. Before, the redraw built a
new figure, laid it out and encoded it with ``savefig`` (the baseline below); now
:func:`chassis_lib.viz.explorer.image_explorer` keeps the figure, the update moves the
animated lines, and :class:`~chassis_lib.viz.explorer.BlitRenderer` redraws only those
over the kept background (or the whole kept figure when a limit changed). All are timed
on the same precomputed cases, alternating between two neighbouring ones (one slider
step apart) so that the data change on every redraw; the model's own time per move is
printed beside them. Run with
``make bench`` or ``.venv/bin/python benchmarks/bench_explorers.py``.
"""

from __future__ import annotations

import io
import itertools

import matplotlib

matplotlib.use("Agg")

from matplotlib.figure import Figure
from timing import median_seconds, report  # benchmarks/timing.py, beside this script

from chassis_lib.studies.centramatic import savings_sweep, wheel_end_comparison
from chassis_lib.studies.stefanow2025 import torque_bias_curves
from chassis_lib.units import to_si
from chassis_lib.vehicles.quarter_truck import load_quarter_truck
from chassis_lib.viz.centramatic import plot_wheel_end_comparison
from chassis_lib.viz.explorer import BlitRenderer
from chassis_lib.viz.stefanow2025 import plot_torque_bias_curves

FIGSIZE = (11, 3.8)
DPI = 80
POINT = {"drawbar_pull": 10_000.0, "mu_d": 0.05, "points": 41}


def new_figure_png(plot, case) -> bytes:
    """The former redraw: a new constrained-layout figure, drawn and saved as PNG."""
    fig = Figure(figsize=FIGSIZE, layout="constrained")
    plot(fig.subplots(1, 2), case)
    fig.suptitle("title of the same length as the explorer's")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


def compare(name: str, plot, update, cases: list) -> None:
    """Time the former and the in-place redraw, alternating between ``cases``: moving
    animated artists over the kept background (limits unchanged, the common case), and
    drawing the whole kept figure again (a limit changed)."""
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    artists = plot(fig.subplots(1, 2), cases[0]).animate()
    fig.suptitle("title of the same length as the explorer's", animated=True)
    renderer = BlitRenderer(fig)
    alternate = itertools.cycle(cases)
    former = itertools.cycle(cases)

    def blitted() -> bytes:
        update(artists, next(alternate))
        return renderer.png()

    def full() -> bytes:
        update(artists, next(alternate))
        fig.stale = True  # as after a change of an axis limit
        return renderer.png()

    slow = median_seconds(lambda: new_figure_png(plot, next(former)), repeat=9)
    blits = renderer.blits
    fast = median_seconds(blitted, repeat=9)
    assert renderer.blits > blits, f"no blit: {renderer.full_draws} full draws"
    report(f"{name} redraw, animated artists only", fast, slow, "new figure + savefig")
    report(f"{name} redraw, whole kept figure", median_seconds(full, repeat=9), slow, "the same")


def main() -> None:
    """Time the stefanow2025 and centramatic explorers' redraws and their models."""
    cuts = [torque_bias_curves("sand", load_ratio=r, **POINT) for r in (0.6, 0.61)]
    ratios = iter(0.5 + 0.001 * k for k in range(100))  # a new cut each time: no memo hits
    model = median_seconds(
        lambda: torque_bias_curves("sand", load_ratio=next(ratios), **POINT), repeat=5
    )
    print(f"stefanow2025 model per move (41 steady states): median {model * 1e3:.1f} ms")
    compare(
        "stefanow2025 truck_explorer",
        lambda axes, cut: plot_torque_bias_curves(axes, *cut, mu_d=0.05, load_ratio=0.6),
        lambda artists, cut: artists.update(*cut, mu_d=0.05, load_ratio=0.6),
        cuts,
    )

    truck = load_quarter_truck()

    def runs(oz: float):
        return wheel_end_comparison(
            speed=to_si(57.5, "mph"),
            imbalance=to_si(oz, "oz"),
            damper_degradation=0.3,
            record_time=5.0,
            truck=truck,
        )

    masses = iter(5.0 + 0.1 * k for k in range(100))

    def qt_model() -> None:
        oz = next(masses)
        runs(oz)
        savings_sweep("speed", [to_si(57.5, "mph")], truck=truck, imbalance=to_si(oz, "oz"))

    model = median_seconds(qt_model, repeat=5)
    print(f"centramatic model per move (two 5 s runs, the 2 h saving): median {model * 1e3:.1f} ms")
    compare(
        "centramatic quarter_truck_explorer",
        lambda axes, pair: plot_wheel_end_comparison(axes, *pair, window=0.5),
        lambda artists, pair: artists.update(*pair),
        [runs(10.0), runs(10.5)],
    )


if __name__ == "__main__":
    main()
