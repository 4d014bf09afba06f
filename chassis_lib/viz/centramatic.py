"""Figures and the explorer of the centramatic quarter truck (report Figs. 5, 10-11).

:func:`plot_wheel_end_comparison` draws the velocity difference across the drive wheel
end's shock absorber without and with a balancer, from
:func:`chassis_lib.studies.centramatic.wheel_end_comparison`; its
:class:`WheelEndArtists` move the drawn lines to other runs; and
:func:`quarter_truck_explorer` wires both to ipywidgets sliders through
:func:`chassis_lib.viz.explorer.image_explorer`. ipywidgets is imported only by
:func:`quarter_truck_explorer`; its sliders are in the report's mph and oz and convert to
SI at that edge. :func:`plot_damper_curve` draws the assumed damper curve of Fig. 5, and
:func:`plot_saving_sweeps` the truck's saving over speed, imbalance and damper degradation
(:mod:`chassis_lib.studies.centramatic`'s sweeps beyond the report's one point).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from chassis_lib.studies.centramatic import (
    BalancerBreakEven,
    damper_law_force,
    savings_sweep,
    wheel_end_comparison,
)
from chassis_lib.suspension import DamperCurve
from chassis_lib.units import from_si, to_si
from chassis_lib.validation import require_real
from chassis_lib.vehicles.quarter_truck import (
    QuarterTruckParameters,
    QuarterTruckResult,
    load_quarter_truck,
)
from chassis_lib.viz.explorer import animated_legend, fit_limits, image_explorer, set_limits

__all__ = [
    "DV_MIN_SPAN",
    "WheelEndArtists",
    "plot_damper_curve",
    "plot_saving_sweeps",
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


def plot_damper_curve(
    axes,
    curve: DamperCurve,
    *,
    source_table: pd.DataFrame,
    study_velocity: float,
    plot_velocity: float,
    damper_degradation: float,
    steer_factor: float,
) -> None:
    """Draw the assumed damper curve of Fig. 5: coefficient b(dv) and force F = dv b(dv).

    Left, the damping coefficient: interpolated in the table range, extrapolated
    linearly outside it (dashed), the table points and the degressive law's F/v
    (:func:`~chassis_lib.studies.centramatic.damper_law_force`). Right, the force as
    tabulated, degraded (drive, trailer) and degraded with the steer axle's factor, the
    law and the Project Chrono table it comes from. Both shade the velocities the study
    reaches and mark the table's edges.

    Parameters
    ----------
    axes : sequence of two matplotlib Axes
        Coefficient and force.
    curve : DamperCurve
        From :func:`~chassis_lib.suspension.load_damper_curve` (with its table).
    source_table : pandas.DataFrame
        The Chrono MAN Kat1 table, columns ``velocity_m_s`` [m/s] and ``force_N`` [N]
        (unscaled: drawn times the curve's ``scale``).
    study_velocity : float
        Largest |dv| the scenario reaches [m/s] (shaded).
    plot_velocity : float
        Half-width of the drawn velocity range [m/s] > 0.
    damper_degradation : float
        Damping degradation of the scenario [-] in [0, 1).
    steer_factor : float
        The steer axle's factor on the curve [-].
    """
    plot_velocity = require_real("plot_velocity", plot_velocity, low=0.0, low_open=True)
    ax, bx = axes
    dv = np.linspace(-plot_velocity, plot_velocity, 1601)
    inside = np.abs(dv) <= curve.extrapolation_limit
    coefficient = curve.coefficient(dv)
    ax.plot(dv[inside], coefficient[inside] / 1e3, "C0", label="bCurve, interpolated (table range)")
    for side in (dv < -curve.extrapolation_limit, dv > curve.extrapolation_limit):
        ax.plot(
            dv[side],
            coefficient[side] / 1e3,
            "C0--",
            label="linear extrapolation" if side[-1] else None,
        )
    ax.plot(
        curve.velocities, curve.coefficients / 1e3, "ko", ms=4, label="table (sampled MAN Kat1 law)"
    )
    law = damper_law_force(curve, dv)
    with np.errstate(divide="ignore", invalid="ignore"):
        ax.plot(dv, law / dv / 1e3, color="0.6", lw=1, label="degressive law F/v")
    for axis in (ax, bx):
        axis.axvspan(
            -study_velocity, study_velocity, color="C1", alpha=0.2, label="|dv| of the study"
        )
        axis.axvline(-curve.extrapolation_limit, color="0.5", ls=":", lw=1)
        axis.axvline(curve.extrapolation_limit, color="0.5", ls=":", lw=1)
        axis.set_xlabel("velocity difference dv [m/s] (> 0: extension)")
        axis.grid(True, alpha=0.3)
    ax.set(
        ylabel="damping coefficient b(dv) [kN s/m]",
        title="Fig. 5: damping coefficient (assumed curve)",
        ylim=(0.0, None),
    )
    ax.legend(fontsize=8)
    for factor, label in (
        (1.0, "curve as tabulated"),
        (1.0 - damper_degradation, f"drive/trailer, {100 * damper_degradation:g} % degraded"),
        (steer_factor * (1.0 - damper_degradation), f"steer (x {steer_factor:g}), degraded"),
    ):
        bx.plot(dv, curve.force(dv, factor=factor) / 1e3, label=label)
    bx.plot(dv, law / 1e3, color="0.6", lw=1, label="degressive law (not extrapolated)")
    near = source_table[np.abs(source_table["velocity_m_s"]) <= plot_velocity]
    bx.plot(
        near["velocity_m_s"],
        curve.scale * near["force_N"] / 1e3,
        "ks",
        ms=4,
        mfc="none",
        label="Chrono MAN Kat1 table",
    )
    bx.set(ylabel="damper force F = dv b(dv) [kN]", title="force and the factors of Sections 2.2-3")
    bx.legend(fontsize=8)


def plot_saving_sweeps(
    axes,
    *,
    by_speed: pd.DataFrame,
    by_wide_speed: pd.DataFrame,
    by_imbalance: pd.DataFrame,
    by_degradation: pd.DataFrame,
    band: pd.DataFrame,
    closed_speeds,
    closed_power,
    break_even: BalancerBreakEven,
    report_saving: float,
    report_truck_power: float,
    truck: QuarterTruckParameters | None = None,
) -> None:
    """Draw the truck's saving over speed, imbalance and degradation, and its powers.

    Four panels: the saving over speed with the uncertainty band (and the speeds beyond
    the simulated range, open markers); over the imbalance, with the fitted
    ``a + b m^2`` extrapolated to its zero; over the damper degradation; and the mean
    powers over speed (closed-form damping, the damping the balancers save, the rolling
    resistance they add) against the report's saving. Speeds in mph, masses in oz.

    Parameters
    ----------
    axes : 2x2 array of matplotlib Axes
    by_speed, by_wide_speed, by_imbalance, by_degradation : pandas.DataFrame
        :func:`~chassis_lib.studies.centramatic.savings_sweep` over ``"speed"`` [m/s]
        (the simulated range and beyond it), ``"imbalance"`` [kg] and
        ``"damper_degradation"`` [-].
    band : pandas.DataFrame
        :func:`~chassis_lib.studies.centramatic.uncertainty_band` (saving [-] over speed).
    closed_speeds, closed_power : array_like
        Speeds [m/s] and :func:`~chassis_lib.studies.centramatic.closed_form_damping_power`
        [W] at them.
    break_even : BalancerBreakEven
        From :func:`~chassis_lib.studies.centramatic.balancer_break_even`.
    report_saving : float
        The report's saving [%] (Table 1), quoted in a title.
    report_truck_power : float
        The report's saving as a mean power of the whole truck [W].
    truck : QuarterTruckParameters, optional
        The truck of the sweeps (its report point is marked); ``None`` loads
        ``data/centramatic``.
    """
    truck = load_quarter_truck() if truck is None else truck
    report_mph = from_si(truck.speed, "mph")
    imbalance_oz = from_si(truck.imbalance, "oz")
    speeds_mph = from_si(by_speed.index.to_numpy(), "mph")
    wide_mph = from_si(by_wide_speed.index.to_numpy(), "mph")
    scales = band["damper_scale"].columns
    factors = band["tyre_stiffness_factor"].columns
    ax, bx, cx, dx = axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]
    ax.fill_between(
        from_si(band.index.to_numpy(), "mph"),
        100 * band.min(axis=1),
        100 * band.max(axis=1),
        color="C0",
        alpha=0.2,
        label=f"damper x{min(scales):g}-{max(scales):g}, k_z x{min(factors):g}-{max(factors):g}",
    )
    ax.plot(speeds_mph, 100 * by_speed["saving"], "C0o-", ms=3, label="simulation (report inputs)")
    ax.plot(
        wide_mph,
        100 * by_wide_speed["saving"],
        "C0o--",
        ms=3,
        mfc="none",
        label=f"beyond {np.max(speeds_mph):g} mph",
    )
    ax.axvline(report_mph, color="0.5", ls=":")
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set(
        xlabel="truck speed [mph]",
        ylabel="saving (W_o - W_n) / W_o [%]",
        title=f"over speed (report: {report_saving:+.2f} % at {report_mph:g} mph, off scale)",
    )
    ax.legend(fontsize=8)
    imbalances_oz = from_si(by_imbalance.index.to_numpy(), "oz")
    bx.plot(imbalances_oz, 100 * by_imbalance["saving"], "C1o-", ms=3, label="simulation")
    break_even_oz = from_si(break_even.imbalance, "oz")
    extended = np.linspace(0.0, max(np.max(imbalances_oz), 1.2 * break_even_oz), 200)
    bx.plot(
        extended,
        100 * break_even.saving_at_imbalance(to_si(extended, "oz")),
        "C1--",
        lw=1,
        label="a + b m^2, extrapolated",
    )
    bx.axvline(imbalance_oz, color="0.5", ls=":")
    bx.axhline(0.0, color="0.3", lw=0.8)
    bx.set(
        xlabel="imbalance per wheel end [oz]",
        ylabel="saving [%]",
        title=f"over the imbalance ({report_mph:g} mph)",
    )
    bx.legend(fontsize=8)
    cx.plot(100 * by_degradation.index.to_numpy(), 100 * by_degradation["saving"], "C2o-", ms=3)
    cx.axvline(100 * truck.damper_degradation, color="0.5", ls=":")
    cx.set(
        xlabel="damping degradation [%]",
        ylabel="saving [%]",
        title=f"over the damper degradation ({report_mph:g} mph, {imbalance_oz:g} oz)",
    )
    dx.semilogy(
        from_si(np.asarray(closed_speeds, dtype=float), "mph"),
        closed_power,
        color="0.4",
        label="closed form, linearised damper",
    )
    dx.semilogy(
        speeds_mph,
        by_speed["damping_saved_W"],
        "C0o",
        ms=3,
        label="simulation: damping the balancers save",
    )
    dx.semilogy(wide_mph, by_wide_speed["damping_saved_W"], "C0o", ms=3, mfc="none")
    dx.semilogy(
        np.concatenate([speeds_mph, wide_mph]),
        pd.concat([by_speed, by_wide_speed])["rolling_added_W"],
        "C3-",
        label="simulation: rolling resistance the balancers add",
    )
    dx.axhline(
        report_truck_power,
        color="0.3",
        ls="--",
        label=f"report's saving, {report_truck_power:,.0f} W",
    )
    dx.set(
        xlabel="truck speed [mph]",
        ylabel="truck mean power [W]",
        title=f"the imbalance against the balancers' weight ({imbalance_oz:g} oz)",
        ylim=(1e-3, 1e4),
    )
    dx.legend(fontsize=8)
    for axis in axes.flat:
        axis.grid(True, alpha=0.3)
