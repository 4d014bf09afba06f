"""Figures and the explorer of the centramatic quarter truck (report Figs. 10-11).

:func:`plot_wheel_end_comparison` draws the velocity difference across the drive wheel
end's shock absorber without and with a balancer, from
:func:`chassis_lib.studies.centramatic.wheel_end_comparison`; its
:class:`WheelEndArtists` move the drawn lines to other runs; and
:func:`quarter_truck_explorer` wires both to ipywidgets sliders through
:func:`chassis_lib.viz.explorer.image_explorer`. ipywidgets is imported only by
:func:`quarter_truck_explorer`; its sliders are in the report's mph and oz and convert to
SI at that edge.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from chassis_lib.studies.centramatic import savings_sweep, wheel_end_comparison
from chassis_lib.units import to_si
from chassis_lib.validation import require_real
from chassis_lib.vehicles.quarter_truck import QuarterTruckResult, load_quarter_truck
from chassis_lib.viz.explorer import animated_legend, fit_limits, image_explorer, set_limits

__all__ = [
    "DV_MIN_SPAN",
    "WheelEndArtists",
    "plot_wheel_end_comparison",
    "quarter_truck_explorer",
]


#: Smallest span of the velocity axes [m/s]: a balanced wheel end's dv is round-off
#: (~1e-16 m/s) and is drawn as a flat line, not blown up to fill the axes.
DV_MIN_SPAN = 2e-3


@dataclasses.dataclass
class WheelEndArtists:
    """The lines :func:`plot_wheel_end_comparison` drew, to move them to new runs.

    Attributes
    ----------
    axes : tuple of matplotlib Axes
        The whole series and its last ``window`` seconds.
    lines : dict
        ``(case, panel)`` -> ``Line2D``, case ``"without"`` or ``"with_balancer"``,
        panel ``"whole"`` or ``"zoom"``.
    window : float
        Length of the zoomed window [s].
    animated : bool
        Whether the lines and the legend are animated (:meth:`animate`).
    legend_lines : list
        The lines the legend shows (it is rebuilt only when they change).
    """

    axes: tuple
    lines: dict
    window: float
    animated: bool = False
    legend_lines: list = dataclasses.field(default_factory=list)

    def update(
        self, without: QuarterTruckResult, with_balancer: QuarterTruckResult | None = None
    ) -> WheelEndArtists:
        """Draw other runs on the same lines; ``with_balancer=None`` hides its curves.

        Each velocity axis fits the curves shown, at least :data:`DV_MIN_SPAN` wide and
        rounded to tick values; limits and the legend change only when they must (once
        animated, for an explorer, an axis keeps its limits while the curves fill at
        least 60 % of them).
        """
        shown = {"whole": [], "zoom": []}
        for case, result in (("without", without), ("with_balancer", with_balancer)):
            for panel in ("whole", "zoom"):
                line = self.lines.get((case, panel))
                if line is None:
                    continue
                line.set_visible(result is not None)
                if result is None:
                    continue
                t = result.series.index.to_numpy()
                dv = result.series["damper_velocity"].to_numpy()
                if panel == "zoom":
                    late = t >= t[-1] - self.window
                    t, dv = t[late], dv[late]
                line.set_data(t, dv)
                shown[panel].append((t, dv))
        end = max(float(t[-1]) for t, _ in shown["whole"])
        start = min(float(t[0]) for t, _ in shown["whole"])
        for ax, panel in zip(self.axes, ("whole", "zoom"), strict=True):
            set_limits(ax, "x", (start if panel == "whole" else end - self.window, end))
            velocities = np.concatenate([dv for _, dv in shown[panel]])
            kept = ax.get_ylim() if self.animated else None  # an explorer's axes stay put
            limits = fit_limits(velocities, min_span=DV_MIN_SPAN, nice=True, keep=kept)
            set_limits(ax, "y", limits)
        whole = [line for (_, p), line in self.lines.items() if p == "whole" and line.get_visible()]
        if self.axes[0].get_legend() is None or self.legend_lines != whole:
            legend_options = {"handles": whole, "fontsize": 8, "loc": "upper right"}
            if self.animated:
                animated_legend(self.axes[0], **legend_options)
            else:
                self.axes[0].legend(**legend_options)
            self.legend_lines = whole
        return self

    def animate(self) -> WheelEndArtists:
        """Mark the lines and the legend as animated (for a blitting explorer).

        Animated artists are left out of a normal draw (``plt.show``, ``savefig``):
        only :func:`~chassis_lib.viz.explorer.image_explorer` draws them.
        """
        self.animated = True
        for artist in [*self.lines.values(), self.axes[0].get_legend()]:
            artist.set_animated(True)
        return self


def plot_wheel_end_comparison(
    axes,
    without: QuarterTruckResult,
    with_balancer: QuarterTruckResult | None = None,
    *,
    window: float = 1.0,
) -> WheelEndArtists:
    """Draw the damper velocity difference without and with a balancer (Figs. 10-11).

    Parameters
    ----------
    axes : sequence of two matplotlib Axes
        The whole recorded series, and its last ``window`` seconds.
    without, with_balancer : QuarterTruckResult
        From :func:`~chassis_lib.studies.centramatic.wheel_end_comparison` (with recorded
        series); ``with_balancer=None``
        draws the case without balancer only.
    window : float
        Length of the zoomed window [s] > 0.

    Returns
    -------
    WheelEndArtists
        The lines, whose :meth:`~WheelEndArtists.update` draws other runs in place.

    Notes
    -----
    Each velocity axis fits its curves but spans at least :data:`DV_MIN_SPAN`, so that
    a wheel end without oscillation (no imbalance, or the balancer) shows a flat line.
    """
    window = require_real("window", window, low=0.0, low_open=True, unit="s")
    whole, zoom = axes
    cases = [("without", without, "no balancer (Fig. 10)", "-")]
    if with_balancer is not None:
        cases.append(("with_balancer", with_balancer, "with balancer (Fig. 11)", "--"))
    lines = {}
    for case, _, label, style in cases:
        (lines[(case, "whole")],) = whole.plot([], [], style, lw=0.8, label=label)
        (lines[(case, "zoom")],) = zoom.plot([], [], style, lw=1.2, label=label)
    for ax in axes:
        ax.axhline(0.0, color="0.5", lw=0.5)
        ax.set(xlabel="time t [s]", ylabel="damper velocity difference dv [m/s]")
        ax.grid(True, alpha=0.3)
    zoom.set_title(f"last {window:g} s")
    artists = WheelEndArtists(axes=(whole, zoom), lines=lines, window=window)
    return artists.update(without, with_balancer)


def quarter_truck_explorer(
    *,
    speed_mph: float = 57.5,
    imbalance_oz: float = 10.0,
    damper_degradation: float = 0.3,
    balancer: bool = True,
    record_time: float = 5.0,
):
    """ipywidgets explorer: speed, imbalance, damper degradation and the balancer.

    Each change simulates the drive wheel end without and with a balancer for
    ``record_time`` seconds (a few hundredths of a second), draws the damper velocity
    difference (:func:`plot_wheel_end_comparison`, the balancer's curve only when the
    box is ticked) and titles the figure with the truck's W_o, W_n and saving over the
    report's 2 h (:func:`~chassis_lib.studies.centramatic.savings_sweep` at one point), through
    :func:`chassis_lib.viz.explorer.image_explorer`: the lines move in place, a
    case seen before comes from a cache, and the balancer box only shows or hides a
    curve.

    Parameters
    ----------
    speed_mph : float
        Initial speed [mph], 20-75.
    imbalance_oz : float
        Initial imbalance per wheel end [oz], 0-16.
    damper_degradation : float
        Initial degradation [-], 0-0.5.
    balancer : bool
        Whether the balancer's curve is drawn.
    record_time : float
        Simulated time per redraw [s].

    Returns
    -------
    ipywidgets.VBox
        The controls above the figure; display it in Jupyter.
    """
    from functools import lru_cache

    import ipywidgets as widgets

    truck = load_quarter_truck()
    style = {"description_width": "initial"}
    controls = {
        "speed_mph": widgets.FloatSlider(
            value=speed_mph, min=20.0, max=75.0, step=2.5, description="speed [mph]", style=style
        ),
        "imbalance_oz": widgets.FloatSlider(
            value=imbalance_oz,
            min=0.0,
            max=16.0,
            step=1.0,
            description="imbalance [oz]",
            style=style,
        ),
        "damper_degradation": widgets.FloatSlider(
            value=damper_degradation,
            min=0.0,
            max=0.5,
            step=0.05,
            description="degradation",
            style=style,
        ),
        "balancer": widgets.Checkbox(value=balancer, description="balancer"),
    }

    @lru_cache(maxsize=128)
    def case(speed_mph: float, imbalance_oz: float, degradation: float):
        speed = to_si(speed_mph, "mph")
        mass = to_si(imbalance_oz, "oz")
        runs = wheel_end_comparison(
            speed=speed,
            imbalance=mass,
            damper_degradation=degradation,
            record_time=record_time,
            truck=truck,
        )
        point = savings_sweep(
            "speed", [speed], truck=truck, imbalance=mass, damper_degradation=degradation
        ).iloc[0]
        title = (
            f"{speed_mph:g} mph, {imbalance_oz:g} oz, {100 * degradation:g} % degradation: "
            f"W_o = {point['W_o_kWh']:.3f} kWh, W_n = {point['W_n_kWh']:.3f} kWh, "
            f"saving {100 * point['saving']:+.3f} %"
        )
        return runs, title

    def draw(fig, values: dict):
        (without, with_), title = case(
            values["speed_mph"], values["imbalance_oz"], values["damper_degradation"]
        )
        artists = plot_wheel_end_comparison(fig.subplots(1, 2), without, with_, window=0.5)
        artists.animate()
        heading = fig.suptitle(title, animated=True)

        def update(new: dict) -> None:
            (without, with_), title = case(
                new["speed_mph"], new["imbalance_oz"], new["damper_degradation"]
            )
            artists.update(without, with_ if new["balancer"] else None)
            heading.set_text(title)

        update(values)
        return update

    return image_explorer(controls, draw)
