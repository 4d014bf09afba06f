"""Interactive and static views of the stefanow2025 truck over the torque bias.

:func:`plot_torque_bias_curves` draws a cut through the maps of Figs. 9-15 at fixed mu_d
(:func:`chassis_lib.studies.stefanow2025.torque_bias_curves`) with beta_tb_opt and the
lock area, and :func:`truck_explorer` wires both to ipywidgets sliders (soil, beta_lr,
R_D, mu_d) for use in Jupyter, through :func:`chassis_lib.viz.explorer.image_explorer`.
ipywidgets is imported only by :func:`truck_explorer`, so the rest of the library does
not need it. :func:`plot_pressure_sinkage_paths` draws the pressure-sinkage paths of
Fig. 2 (front wheel, and rear wheel in its rut).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from chassis_lib.soil import Soil, soil_names
from chassis_lib.studies.stefanow2025 import EFFICIENCY_COLUMNS, torque_bias_curves
from chassis_lib.validation import require_int
from chassis_lib.vehicles.offroad_truck import LockedState, torque_bias_lock_range
from chassis_lib.viz.explorer import fit_limits, image_explorer, set_limits

__all__ = [
    "COARSE_STRIDE",
    "EFFICIENCIES",
    "SLIPS",
    "Y_FIT",
    "TorqueBiasArtists",
    "plot_pressure_sinkage_paths",
    "plot_torque_bias_curves",
    "truck_explorer",
]

#: The efficiency columns of :func:`~chassis_lib.studies.stefanow2025.torque_bias_curves`
#: and their legend labels.
EFFICIENCIES = dict(
    zip(
        EFFICIENCY_COLUMNS,
        ("η_d tractive", "η_m mechanical", "η_s slip", "η_t transmission"),
        strict=True,
    )
)


@dataclass
class TorqueBiasArtists:
    """The artists :func:`plot_torque_bias_curves` drew, to move them to another cut.

    Attributes
    ----------
    axes : tuple of matplotlib Axes
        The efficiency axes and the slip axes.
    lines : dict
        Column of the table -> its ``Line2D`` (the four efficiencies and two slips).
    markers : list of dict
        Per axes: ``"lock"`` (the shaded lock area), ``"optimum"`` (beta_tb_opt) and
        ``"load_ratio"`` (beta_lr).
    animated : bool
        Whether the artists are animated (:meth:`animate`); then an axis keeps its
        limits while the curves fill at least 60 % of them.
    """

    axes: tuple
    lines: dict
    markers: list = field(default_factory=list)
    animated: bool = False

    def update(self, table: pd.DataFrame, lock: LockedState, *, mu_d: float, load_ratio: float):
        """Move the curves and markers to another cut (same arguments as the plot).

        The artists are changed in place; an axis limit is set only when it changes
        (:func:`~chassis_lib.viz.explorer.set_limits`).
        """
        x = table.index.to_numpy(float)
        for column, line in self.lines.items():
            line.set_data(x, table[column].to_numpy(float))
        for markers in self.markers:
            markers["lock"].set_visible(lock.carried)
            markers["optimum"].set_visible(lock.carried)
            if lock.carried:
                low, high = torque_bias_lock_range(lock.optimal_torque_bias, mu_d)
                markers["lock"].set_x(float(low))
                markers["lock"].set_width(float(high - low))
                markers["optimum"].set_xdata([lock.optimal_torque_bias] * 2)
            markers["load_ratio"].set_xdata([load_ratio] * 2)
        efficiency_axes, slip_axes = self.axes
        for ax, columns in ((efficiency_axes, list(EFFICIENCIES)), (slip_axes, SLIPS)):
            kept = ax.get_ylim() if self.animated else None  # an explorer's axes stay put
            limits = fit_limits(table[columns].to_numpy(float), **Y_FIT, keep=kept)
            set_limits(ax, "y", limits)
        return self

    def animate(self) -> TorqueBiasArtists:
        """Mark the artists an update moves as animated (for a blitting explorer).

        Animated artists are left out of a normal draw (``plt.show``, ``savefig``):
        only :func:`~chassis_lib.viz.explorer.image_explorer` draws them.
        """
        legends = [ax.get_legend() for ax in self.axes]
        moving = [*self.lines.values(), *(a for m in self.markers for a in m.values())]
        for artist in [*moving, *legends]:
            artist.set_animated(True)
        self.animated = True
        return self


#: The slip columns of :func:`torque_bias_curves`.
SLIPS = ["slip_front", "slip_rear"]
#: How the vertical axes fit the curves: at least 0.05 wide, inside [0, 1.02], rounded.
Y_FIT = {"min_span": 0.05, "bounds": (0.0, 1.02), "nice": True}


def plot_torque_bias_curves(
    axes, table: pd.DataFrame, lock: LockedState, *, mu_d: float, load_ratio: float
) -> TorqueBiasArtists:
    """Draw :func:`~chassis_lib.studies.stefanow2025.torque_bias_curves` on two axes: the
    efficiencies, and the slips.

    The lock area ``beta_tb_opt -/+ mu_d/2`` is shaded and beta_tb_opt dashed (if a
    locked state carries the pull); beta_lr is dotted. Each vertical axis fits its
    curves (:func:`~chassis_lib.viz.explorer.fit_limits` with :data:`Y_FIT`: at least
    0.05 wide, inside [0, 1.02], rounded to tick values).

    Returns
    -------
    TorqueBiasArtists
        The artists, whose :meth:`~TorqueBiasArtists.update` moves them to another cut.
    """
    efficiency_axes, slip_axes = axes
    lines = {}
    for name, label in EFFICIENCIES.items():
        (lines[name],) = efficiency_axes.plot(table.index, table[name], label=label)
    (lines["slip_front"],) = slip_axes.plot(table.index, table["slip_front"], label="front axle")
    (lines["slip_rear"],) = slip_axes.plot(
        table.index, table["slip_rear"], label="rear axle (in the rut)"
    )
    markers = []
    for ax in axes:
        markers.append(
            {
                "lock": ax.axvspan(0.0, 0.0, color="0.85", zorder=0),
                "optimum": ax.axvline(0.0, color="k", ls="--", lw=1),
                "load_ratio": ax.axvline(load_ratio, color="k", ls=":", lw=1),
            }
        )
        ax.set_xlabel("torque bias β_tb [-]")
        ax.set_xlim(0.0, 1.0)
    efficiency_axes.set_ylabel("efficiency [-]")
    slip_axes.set_ylabel("slip [-]")
    efficiency_axes.legend(fontsize=8, loc="lower center")
    slip_axes.legend(fontsize=8)
    artists = TorqueBiasArtists(axes=(efficiency_axes, slip_axes), lines=lines, markers=markers)
    return artists.update(table, lock, mu_d=mu_d, load_ratio=load_ratio)


#: The explorer first draws every ``COARSE_STRIDE``-th torque bias of its cut, then the rest.
COARSE_STRIDE = 4


def truck_explorer(
    *,
    soil: str = "sand",
    load_ratio: float = 0.6,
    drawbar_pull: float = 10_000.0,
    mu_d: float = 0.05,
    points: int = 41,
):
    """ipywidgets explorer: soil, beta_lr, R_D and mu_d sliders over the torque-bias cut.

    Each change solves the steady states of the new cut and moves the curves of
    :func:`plot_torque_bias_curves` in place (:func:`image_explorer`). The model takes
    most of a move's time, so a new cut is drawn in two passes: every
    :data:`COARSE_STRIDE`-th of the ``points`` torque biases first (an answer in a
    fraction of the time), then all of them. A cut seen before comes from a cache.

    Returns
    -------
    ipywidgets.VBox
        The controls above the figure; display it in Jupyter.
    """
    import ipywidgets as widgets

    style = {"description_width": "initial"}
    controls = {
        "soil": widgets.Dropdown(options=soil_names(), value=soil, description="soil"),
        "load_ratio": widgets.FloatSlider(
            value=load_ratio, min=0.3, max=0.7, step=0.01, description="β_lr", style=style
        ),
        "drawbar_pull": widgets.FloatSlider(
            value=drawbar_pull,
            min=0.0,
            max=60_000.0,
            step=1_000.0,
            description="R_D [N]",
            style=style,
        ),
        "mu_d": widgets.FloatSlider(
            value=mu_d, min=0.0, max=0.4, step=0.01, description="μ_d", style=style
        ),
    }
    grid = np.linspace(0.0, 1.0, require_int("points", points, low=2, high=10_001))
    coarse = list(grid[::COARSE_STRIDE]) + ([grid[-1]] if (len(grid) - 1) % COARSE_STRIDE else [])
    rest = [b for b in grid if b not in set(coarse)]
    cuts: dict[tuple, tuple[pd.DataFrame, LockedState]] = {}

    def solve(values: dict, biases: list) -> tuple[pd.DataFrame, LockedState]:
        return torque_bias_curves(
            values["soil"],
            load_ratio=values["load_ratio"],
            drawbar_pull=values["drawbar_pull"],
            mu_d=values["mu_d"],
            points=points,
            biases=biases,
        )

    def title(values: dict, lock: LockedState) -> str:
        optimum = f"β_tb,opt = {lock.optimal_torque_bias:.3f}" if lock.carried else "no lock"
        return f"{values['soil']}: {optimum}"

    def draw(fig, values: dict):
        table, lock = cuts.setdefault(tuple(values.values()), solve(values, list(grid)))
        artists = plot_torque_bias_curves(
            fig.subplots(1, 2), table, lock, mu_d=values["mu_d"], load_ratio=values["load_ratio"]
        ).animate()
        heading = fig.suptitle(title(values, lock), animated=True)

        def show(new: dict, table: pd.DataFrame, lock: LockedState) -> None:
            artists.update(table, lock, mu_d=new["mu_d"], load_ratio=new["load_ratio"])
            heading.set_text(title(new, lock))

        def update(new: dict):
            key = tuple(new.values())
            if key in cuts:
                show(new, *cuts[key])
                return
            first, lock = solve(new, coarse)
            show(new, first, lock)
            yield  # the coarse cut is sent while the rest is solved
            if rest:
                first = pd.concat([first, solve(new, rest)[0]]).sort_index()
            cuts[key] = first, lock
            show(new, first, lock)

        return update

    return image_explorer(controls, draw)


def plot_pressure_sinkage_paths(
    ax,
    paths: dict[str, pd.DataFrame],
    printed: pd.DataFrame,
    soil: Soil,
    *,
    width: float,
    front_sinkage: float,
    rear_sinkage: float,
) -> None:
    """Draw the pressure-sinkage paths of Fig. 2 on ``ax``, in cm and kPa.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    paths : dict
        Label -> path, exactly two (:func:`chassis_lib.soil.pressure_sinkage_path`: ``branch``
        ``"loading"``/``"unloading"``, ``sinkage`` [m], ``pressure`` [Pa]), the front
        wheel first (blue), then the rear wheel in the rut (red); loading solid,
        unloading dashed.
    printed : pandas.DataFrame
        The rear wheel's path with Eq. (14) as printed (reloading ``k_E z``); its loading
        branch is drawn dotted up to ``front_sinkage``.
    soil : Soil
        The soil, for the primary curve (Eq. 1), drawn grey up to ``rear_sinkage``.
    width : float
        Plate (wheel) width of the primary curve [m].
    front_sinkage, rear_sinkage : float
        Sinkage of the front and rear wheel [m].
    """
    for (label, path), colour in zip(paths.items(), ("C0", "C3"), strict=True):
        for branch, style in (("loading", "-"), ("unloading", "--")):
            part = path[path["branch"] == branch]
            ax.plot(
                100 * part["sinkage"],
                1e-3 * part["pressure"],
                style,
                color=colour,
                label=f"{label}, {branch}",
                zorder=3 if label == "front wheel" else 2,  # the rear reloads along its unloading
            )
    reload = printed[(printed["branch"] == "loading") & (printed["sinkage"] <= front_sinkage)]
    ax.plot(
        100 * reload["sinkage"],
        1e-3 * reload["pressure"],
        ":",
        color="0.4",
        label="Eq. (14) as printed, k_E z",
    )
    depth = np.linspace(0.0, rear_sinkage, 200)
    ax.plot(
        100 * depth,
        1e-3 * soil.pressure(depth, width),
        color="0.7",
        lw=0.8,
        zorder=0,
        label="primary curve (Eq. 1)",
    )
    ax.set(xlabel="sinkage z [cm]", ylabel="pressure p [kPa]")
