"""Figures and the explorer of tum2016: the two-track drives (the gap attribution's
waterfall, the loss distribution of Fig. 12 and its explorer, Fig. 13) and the component
sub-models of Section 3.2.

* :func:`plot_waterfall`: one Fig. 12 number after every step of the gap attribution
  (:func:`chassis_lib.studies.tum2016.waterfall_frame`).
* :func:`plot_loss_distribution` draws Fig. 12 for one set of energies on given axes,
  and :func:`loss_explorer` wires it to ipywidgets sliders over the response surface
  (:func:`chassis_lib.studies.tum2016.predict_losses`,
  :func:`chassis_lib.viz.explorer.image_explorer`), moving the drawn artists in place.
* :func:`stacked_bars`: the groups of the chassis losses stacked per case, a group too
  small to draw named with its value instead of an invisible bar.
* :func:`plot_chassis_share_and_groups` (Fig. 12 of one drive, paper beside it),
  :func:`plot_variation_band` (Fig. 12 with the band of the parameter variations),
  :func:`plot_potentials` (Fig. 13), :func:`plot_slip_stiffness_study` (the tyre study of
  the gap attribution).
* The component sub-models of Section 3.2: :func:`plot_bearing_loads` (Fig. 2, Eqs.
  7-10), :func:`plot_joint_angles_and_efficiency` (Figs. 3-4),
  :func:`plot_transfer_function` (Fig. 7), :func:`plot_disc_rotation` (Figs. 6 and 8).

ipywidgets is imported only by :func:`loss_explorer`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd

from chassis_lib.losses.driveshaft import DriveShaft, joint_efficiency
from chassis_lib.studies.tum2016 import (
    DRIVING_STYLES,
    EXPLORER_LEVERS,
    POTENTIALS,
    SURFACE_ROADS,
    ArticulationSweeps,
    DiscRotationStudy,
    TransferFunctionCurves,
    VariationBand,
    WheelLoadCase,
    chassis_shares,
    load_explorer_surface,
    loss_distribution,
    predict_losses,
)
from chassis_lib.viz.explorer import fit_limits, image_explorer, set_limits

__all__ = [
    "BASE_FIT",
    "INVISIBLE_SHARE",
    "LossDistributionArtists",
    "StackedBars",
    "loss_explorer",
    "plot_bearing_loads",
    "plot_chassis_share_and_groups",
    "plot_disc_rotation",
    "plot_joint_angles_and_efficiency",
    "plot_loss_distribution",
    "plot_potentials",
    "plot_slip_stiffness_study",
    "plot_transfer_function",
    "plot_variation_band",
    "plot_waterfall",
    "stacked_bars",
]


def plot_waterfall(ax, table: pd.DataFrame, quantity: str, labels: Mapping[str, str]) -> None:
    """Draw the waterfall of one Fig. 12 number on ``ax``, as horizontal bars (one row per
    step, the first at the top): the first version's value from zero, each step's change
    as a floating bar (green towards the paper, red away) labelled with its change, and
    the paper's value as a dashed line, given in the title. Narrow enough for a book's
    content column when the panels are stacked (one per number)."""
    steps = [c for c in table.columns if c in labels]
    values = 100.0 * table.loc[quantity, steps].to_numpy(dtype=float)
    paper = 100.0 * float(table.loc[quantity, "paper"])
    y = np.arange(len(steps))
    ax.barh(y[0], values[0], color="0.55", height=0.6)
    # labels on a light box: readable where they meet the paper's line
    box = {"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8}
    ax.annotate(f"{values[0]:.1f}", (values[0], y[0]), xytext=(3, 0), textcoords="offset points",
                va="center", ha="left", fontsize=8, bbox=box)  # fmt: skip
    for k in range(1, len(steps)):
        change = values[k] - values[k - 1]
        toward = abs(values[k] - paper) < abs(values[k - 1] - paper)
        ax.barh(y[k], change, left=values[k - 1], height=0.6,
                color="tab:green" if toward else "tab:red")  # fmt: skip
        ax.annotate(f"{change:+.1f}", (max(values[k], values[k - 1]), y[k]), xytext=(3, 0),
                    textcoords="offset points", va="center", ha="left", fontsize=8,
                    bbox=box)  # fmt: skip
    ax.plot(values, y, "k|", ms=8)
    ax.axvline(paper, color="k", ls="--", lw=1)
    ax.set_yticks(y, [labels[s] for s in steps], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0.0, 1.12 * max(values.max(), paper))
    ax.set_xlabel("per cent", fontsize=8)
    ax.tick_params(axis="x", labelsize=8)
    ax.set_title(f"{quantity} (paper {paper:g} %, dashed)", fontsize=9, loc="left")
    ax.grid(True, axis="x", alpha=0.3)


class StackedBars(NamedTuple):
    """What :func:`stacked_bars` drew: the bar heights and the legend entries, in the
    order of the table's columns."""

    heights: np.ndarray
    handles: list
    labels: list


def stacked_bars(ax, table: pd.DataFrame, *, colours=None, negligible: float = 0.005,
                 unit: str = "", width: float = 0.6) -> StackedBars:  # fmt: skip
    """Stack the columns of ``table`` as bars over its rows (one bar per row) on ``ax``.

    A column whose largest magnitude is below ``negligible`` times the largest bar would
    be an invisible bar with a legend patch: it is not drawn, and its legend entry (a
    handle without a patch) gives its largest magnitude instead (camber and toe, about
    zero). Negative values of a drawn column are clipped at zero.

    Returns
    -------
    StackedBars
        The height of each bar (the sum of the drawn columns) and the legend entries
        (``ax.legend(result.handles, result.labels)``).
    """
    from matplotlib.lines import Line2D

    data = table.astype(float)
    totals = data.clip(lower=0.0).sum(axis=1).to_numpy()
    scale = float(totals.max()) if totals.size and totals.max() > 0.0 else 1.0
    bottom = np.zeros(len(data))
    x = np.arange(len(data))
    handles, labels = [], []
    for k, column in enumerate(data.columns):
        values = data[column].to_numpy()
        if np.abs(values).max() < negligible * scale:
            handles.append(Line2D([], [], ls="none"))
            labels.append(f"{column}: not drawn, |x| <= {np.abs(values).max():.1g} {unit}".rstrip())
            continue
        bars = ax.bar(x, np.clip(values, 0.0, None), bottom=bottom, width=width,
                      color=None if colours is None else colours[k], label=column)  # fmt: skip
        handles.append(bars)
        labels.append(column)
        bottom += np.clip(values, 0.0, None)
    ax.set_xticks(x, list(data.index))
    return StackedBars(bottom, handles, labels)


#: Share of the chassis losses [-] below which a group's bar would not be visible: its
#: label gives the value instead ("tyre camber and toe", about zero).
INVISIBLE_SHARE = 0.005
#: How the left axis of :func:`plot_loss_distribution` fits the two bars and the paper's
#: value [%]: from zero, at least 20 points, rounded up to a tick value.
BASE_FIT = {"min_span": 20.0, "margin": 0.0, "bounds": (0.0, 100.0), "nice": True}


def _share_label(value: float) -> str:
    """Label of a group bar [%]: the value, and for a bar too small to see, that it is."""
    if abs(value) < 100.0 * INVISIBLE_SHARE:
        return f"{value:.2f} % (too small to draw)"
    return f"{value:.1f} %"


@dataclass
class LossDistributionArtists:
    """What :func:`plot_loss_distribution` drew, to move it to other energies in place.

    Attributes
    ----------
    axes : tuple of matplotlib Axes
        The base axes (left) and the group axes (right).
    base_bars, base_labels : list
        The two bars of the chassis share (differential outputs, battery) and their labels.
    group_bars, group_labels : list
        One bar and one label per group of
        :data:`~chassis_lib.studies.tum2016.DISTRIBUTION_GROUPS`.
    title : matplotlib Text
        The title of the group axes.
    paper_share : float or None
        The paper's chassis share [%] drawn on the left, kept inside the fitted limits.
    shares : pandas.Series
        The group shares of the energies drawn last [-].
    animated : bool
        Whether the moving artists are animated (:meth:`animate`): then the left axis keeps
        its limits while the bars fill enough of them.
    """

    axes: tuple
    base_bars: list
    base_labels: list
    group_bars: list
    group_labels: list
    title: object
    paper_share: float | None = None
    shares: pd.Series | None = None
    animated: bool = False

    def update(self, energy: pd.Series, *, title: str | None = None) -> LossDistributionArtists:
        """Move the bars, labels and title to ``energy`` (same form as the plot's)."""
        chassis, diff, batt, _ = chassis_shares(energy)
        self.shares = loss_distribution(chassis)
        for bar, label, value in zip(self.base_bars, self.base_labels, (diff, batt), strict=True):
            bar.set_height(100.0 * value)
            label.xy = (bar.get_x() + 0.5 * bar.get_width(), 100.0 * value)
            label.set_text(f"{100.0 * value:.1f} %")
        for bar, label, value in zip(
            self.group_bars, self.group_labels, 100.0 * self.shares.to_numpy(), strict=True
        ):
            bar.set_width(value)
            label.xy = (max(value, 0.0), bar.get_y() + 0.5 * bar.get_height())
            label.set_text(_share_label(value))
        if title is not None:
            self.title.set_text(title)
        drawn = [100.0 * diff, 100.0 * batt]
        if self.paper_share is not None:
            drawn.append(self.paper_share)
        left = self.axes[0]
        kept = left.get_ylim() if self.animated else None
        high = max(drawn) * 1.12  # room for the labels above the bars
        set_limits(left, "y", fit_limits([0.0, high], **BASE_FIT, keep=kept))
        return self

    def animate(self) -> LossDistributionArtists:
        """Mark the artists an update moves as animated (for a blitting explorer); they are
        then left out of a normal draw and drawn by the explorer only."""
        moving = [*self.base_bars, *self.base_labels, *self.group_bars, *self.group_labels]
        for artist in [*moving, self.title]:
            artist.set_animated(True)
        self.animated = True
        return self


def plot_loss_distribution(axes, energy: pd.Series, *, paper: Mapping[str, float] | None = None,
                           title: str = "") -> LossDistributionArtists:  # fmt: skip
    """Draw Fig. 12 for one set of energies on two axes: the chassis share of the
    consumption at the differential outputs and at the battery (left, the axis fitted to
    the bars and the paper's value), the groups' shares of the chassis losses (right), the
    paper's values as grey bars when given. A group too small to see is labelled with its
    value. Returns the artists (:class:`LossDistributionArtists`; ``.shares`` holds the
    group shares), whose ``update`` moves them to other energies."""
    left, right = axes
    chassis, diff, batt, _ = chassis_shares(energy)
    shares = loss_distribution(chassis)
    bars = left.bar([0, 1], [100 * diff, 100 * batt], color=["tab:blue", "tab:purple"], width=0.6)
    base_labels = [
        left.annotate("", (k, 0.0), xytext=(0, 2), textcoords="offset points", ha="center",
                      va="bottom", fontsize=8)
        for k in range(2)
    ]  # fmt: skip
    paper_share = None
    if paper is not None and "chassis share" in paper:
        paper_share = 100 * paper["chassis share"]
        left.axhline(paper_share, color="k", ls="--", lw=1, label="paper")
        left.legend(fontsize=7, loc="upper right")
    left.set_xticks([0, 1], ["differential\noutputs", "battery"], fontsize=8)
    left.set(ylabel="chassis losses / consumption [%]")
    y = np.arange(len(shares))
    group_bars = right.barh(y - 0.2, 100 * shares.to_numpy(), height=0.4, label="model")
    if paper is not None:
        values = [100 * paper.get(g, np.nan) for g in shares.index]
        right.barh(y + 0.2, np.nan_to_num(values), height=0.4, color="0.6", label="paper")
    group_labels = [
        right.annotate("", (0.0, k - 0.2), xytext=(3, 0), textcoords="offset points",
                       va="center", fontsize=7)
        for k in range(len(shares))
    ]  # fmt: skip
    right.set_yticks(y, [g.replace(", ", ",\n") for g in shares.index], fontsize=7)
    right.invert_yaxis()
    right.set(xlabel="share of the chassis losses [%]", xlim=(0, 100))
    right.legend(fontsize=7, loc="lower right")
    heading = right.set_title(title, fontsize=9)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    artists = LossDistributionArtists(
        axes=(left, right), base_bars=list(bars), base_labels=base_labels,
        group_bars=list(group_bars), group_labels=group_labels, title=heading,
        paper_share=paper_share,
    )  # fmt: skip
    return artists.update(energy)


def loss_explorer(surface: pd.DataFrame | None = None, *, paper: Mapping[str, float] | None = None):
    """ipywidgets explorer of Fig. 12 over the levers: rolling-resistance coefficient,
    brake clearance, tyre slip-stiffness scaling, damper scaling, road class and driving
    style, from the response surface (:func:`~chassis_lib.studies.tum2016.predict_losses`:
    a table look-up).

    The figure is drawn once (:func:`plot_loss_distribution`); a change moves its bars,
    labels and title in place (:meth:`LossDistributionArtists.update`), and
    :func:`chassis_lib.viz.explorer.image_explorer` redraws only those over the kept
    background (the axes change only when the left bars outgrow their fitted limits).
    """
    import ipywidgets as widgets

    table = surface if surface is not None else load_explorer_surface()
    style = {"description_width": "initial"}
    controls = {
        "rolling_resistance": widgets.FloatSlider(
            value=0.010, min=0.004, max=0.016, step=0.001, readout_format=".3f",
            description="f_R", style=style,
        ),
        "finger_clearance": widgets.FloatSlider(
            value=0.0, min=0.0, max=0.08, step=0.005, readout_format=".3f",
            description="finger-pad clearance [mm]", style=style,
        ),
        "tyre_stiffness": widgets.FloatSlider(
            value=1.0, min=0.35, max=1.4, step=0.05, description="slip stiffness x",
            style=style,
        ),
        "damper_scale": widgets.FloatSlider(
            value=1.0, min=0.5, max=2.0, step=0.05, description="damping x", style=style
        ),
        "road_class": widgets.Dropdown(options=list(SURFACE_ROADS), value="B",
                                       description="road class"),
        "style": widgets.Dropdown(options=list(DRIVING_STYLES), value="normal",
                                  description="driving"),
    }  # fmt: skip

    def energy_of(values: dict) -> pd.Series:
        levers = {k: values[k] for k in EXPLORER_LEVERS}
        levers["finger_clearance"] = values["finger_clearance"] * 1e-3
        return predict_losses(
            table, road_class=values["road_class"], style=values["style"], **levers
        )

    def title(values: dict) -> str:
        return f"class {values['road_class']}, {values['style']} driving"

    def draw(fig, values: dict):
        axes = fig.subplots(1, 2, gridspec_kw={"width_ratios": [0.6, 2]})
        artists = plot_loss_distribution(
            axes, energy_of(values), paper=paper, title=title(values)
        ).animate()

        def update(new: dict) -> None:
            artists.update(energy_of(new), title=title(new))

        return update

    return image_explorer(controls, draw, figsize=(11, 4.2))


def plot_potentials(
    top, bottom, effects: Mapping[str, pd.DataFrame], order: pd.DataFrame, *, ordered_alike: bool
) -> None:
    """Draw Fig. 13 on two axes.

    Top: the primary and secondary effect of each technology of
    :data:`~chassis_lib.studies.tum2016.POTENTIALS` on the battery's base (a secondary
    effect of the primary's sign continues its bar, one of the other sign starts at zero),
    the total as a dot and the total at the differential outputs as a ring, in per cent of
    the baseline's consumption. Bottom: each component's share of the baseline chassis
    losses beside the technology's total saving, both in per cent of the chassis losses
    (symmetric-log axis), titled by whether their order is alike.

    Parameters
    ----------
    top, bottom : matplotlib Axes
    effects : mapping
        ``"battery"`` and ``"differential"`` ->
        :func:`~chassis_lib.studies.tum2016.potential_effects` of that base.
    order : pandas.DataFrame
        One row per technology: the component's share [%] (first column) and the total
        saving [% of the chassis losses] (second column).
    ordered_alike : bool
        Whether both columns of ``order`` rank the technologies alike.
    """
    eff = effects["battery"]
    y = np.arange(len(POTENTIALS))
    primary, secondary = eff["primary [%]"].to_numpy(), eff["secondary [%]"].to_numpy()
    top.barh(y, primary, color="tab:blue", label="primary effect")
    stacked = np.where(np.sign(secondary) == np.sign(primary), primary, 0.0)
    top.barh(y, secondary, left=stacked, color="tab:orange", label="secondary effect")
    top.plot(eff["total [%]"], y, "ko", label="total, battery")
    top.plot(
        effects["differential"]["total [%]"],
        y,
        "o",
        mfc="none",
        mec="tab:gray",
        label="total, differential outputs",
    )
    for yi, value in zip(y, eff["total [%]"], strict=True):
        top.annotate(
            f"{value:+.2f} %", (value, yi), xytext=(6, 6), textcoords="offset points", fontsize=8
        )
    top.axvline(0.0, color="k", lw=0.8)
    top.set_yticks(y, eff["label"].tolist())
    top.invert_yaxis()
    top.set(
        xlabel="change of consumption [% of the baseline]  (negative: saving)",
        title="Fig. 13 reproduced",
    )
    top.legend(fontsize=8, loc="lower left")
    bottom.barh(
        y - 0.2,
        order.iloc[:, 0],
        0.4,
        color="tab:gray",
        label="component's share of the chassis losses (Fig. 12)",
    )
    bottom.barh(
        y + 0.2,
        order.iloc[:, 1],
        0.4,
        color="tab:green",
        label="total saving of the technology (Fig. 13)",
    )
    bottom.set_xscale("symlog", linthresh=0.1)
    bottom.axvline(0.0, color="k", lw=0.8)
    bottom.set_yticks(y, eff["label"].tolist())
    bottom.invert_yaxis()
    bottom.set(xlabel="per cent of the baseline chassis losses (symmetric-log axis)",
               title="order alike" if ordered_alike else "order differs")  # fmt: skip
    bottom.legend(fontsize=8, loc="lower right")
    for ax in (top, bottom):
        ax.grid(True, axis="x", alpha=0.3)


def plot_chassis_share_and_groups(
    left,
    right,
    *,
    shares_by_base: Mapping[str, float],
    groups: pd.Series,
    paper: pd.Series,
    paper_share: float,
    expected: tuple[float, float],
    chassis_per_km: float,
) -> None:
    """Draw Fig. 12 of one drive on two axes.

    Left: the chassis share of the consumption on each base (bars labelled with their
    value), the paper's share as a dashed line and the range Section 1.2 expects as a
    band. Right: the groups' shares of the chassis losses beside the paper's (grey), each
    labelled, a group too small to draw or without a value in the paper said so.

    Parameters
    ----------
    left, right : matplotlib Axes
    shares_by_base : mapping
        Bar label -> chassis share of the consumption on that base [-] (two bases).
    groups : pandas.Series
        Share of each group of the chassis losses [-]
        (:func:`~chassis_lib.studies.tum2016.loss_distribution`).
    paper : pandas.Series
        The paper's share of each group, NaN where it gives none [-] (same index).
    paper_share : float
        The paper's chassis share [%].
    expected : tuple of float
        The range Section 1.2 expects [%].
    chassis_per_km : float
        The chassis losses of the drive [Wh/km], for the title.
    """
    left.bar(
        list(shares_by_base),
        100 * np.array(list(shares_by_base.values())),
        color=["tab:purple", "tab:blue"],
    )
    for k, value in enumerate(shares_by_base.values()):
        left.text(k, 100 * value + 0.8, f"{100 * value:.1f} %", ha="center")
    left.axhline(
        paper_share,
        color="k",
        ls="--",
        lw=1,
        label=f"paper: {paper_share:g} % of the vehicle consumption",
    )
    left.axhspan(
        *expected,
        color="tab:green",
        alpha=0.15,
        label=f"{expected[0]:g}-{expected[1]:g} % expected (Section 1.2)",
    )
    left.set(ylabel="chassis losses / consumption [%]", ylim=(0, 50), title="Fig. 12 left")
    left.legend(fontsize=8, loc="upper right")
    y = np.arange(len(groups))
    right.barh(y - 0.2, 100 * groups.to_numpy(), height=0.4, label="reproduced")
    right.barh(y + 0.2, np.nan_to_num(100 * paper.to_numpy()), height=0.4, color="0.6",
               label="paper (brake drag inferred)")  # fmt: skip
    for k, (value, printed) in enumerate(
        zip(100 * groups.to_numpy(), 100 * paper.to_numpy(), strict=True)
    ):
        text = f"{value:.2f} %" + (" (too small to draw)" if abs(value) < 0.5 else "")
        text += "; no value in the paper" if np.isnan(printed) else ""
        right.text(max(value, 0.0) + 0.8, k - 0.2, text, va="center", fontsize=8)
    right.set_yticks(y, list(groups.index))
    right.invert_yaxis()
    right.set(xlabel="share of the chassis losses [%]", xlim=(0, 100),
              title=f"Fig. 12 right: chassis ({chassis_per_km:.1f} Wh/km)")  # fmt: skip
    right.legend(fontsize=8, loc="lower right")
    for ax in (left, right):
        ax.grid(True, axis="x" if ax is right else "y", alpha=0.3)


def plot_variation_band(
    left,
    right,
    band: VariationBand,
    *,
    baseline_share: float,
    straight_share: float,
    paper_share: float,
    expected: tuple[float, float],
) -> None:
    """Draw Fig. 12 with the band of the parameter variations on two axes.

    Left: the chassis share of the battery's energy of the baseline with its range over
    the variations, and of the straight drive on a smooth road, against the paper's share
    (dashed) and the range Section 1.2 expects (band). Right: the baseline's group shares
    with their range, beside the paper's values.

    Parameters
    ----------
    left, right : matplotlib Axes
    band : VariationBand
        :func:`~chassis_lib.studies.tum2016.variation_band`.
    baseline_share, straight_share : float
        Chassis share of the battery's energy of the baseline and the straight smooth
        drive [%].
    paper_share : float
        The paper's chassis share [%].
    expected : tuple of float
        The range Section 1.2 expects [%].
    """
    groups, share_low, share_high = band
    left.bar(["baseline", "straight,\nsmooth"],
             [baseline_share, straight_share], color=["tab:purple", "tab:gray"])  # fmt: skip
    left.errorbar([0], [baseline_share], color="k", capsize=6,
                  yerr=[[baseline_share - share_low], [share_high - baseline_share]])  # fmt: skip
    left.axhline(paper_share, color="k", ls="--", lw=1, label=f"paper: {paper_share:g} %")
    left.axhspan(*expected, color="tab:green", alpha=0.2,
                 label=f"expected {expected[0]:g}-{expected[1]:g} % (Section 1.2)")  # fmt: skip
    left.set(ylabel="chassis losses / battery energy [%]", ylim=(0, 40), title="Fig. 12 left")
    left.legend(fontsize=8, loc="upper right")
    x = np.arange(len(groups))
    base, low, high = groups["baseline [%]"], groups["min [%]"], groups["max [%]"]
    right.bar(x - 0.2, base, 0.4, color="tab:blue", label="baseline")
    right.errorbar(x - 0.2, base, fmt="none", color="k", capsize=5,
                   label="min-max over the variations", yerr=[base - low, high - base])  # fmt: skip
    right.bar(x + 0.2, groups["paper [%]"].fillna(0), 0.4, color="0.6", label="tum2016 Fig. 12")
    for k, (value, printed) in enumerate(zip(base, groups["paper [%]"], strict=True)):
        text = f"{value:.1f}" if abs(value) >= 0.5 else f"{value:.2f}\n(too small\nto draw)"
        right.annotate(text, (k - 0.2, high.iloc[k]), xytext=(0, 3), textcoords="offset points",
                       ha="center", va="bottom", fontsize=8)  # fmt: skip
        if np.isnan(printed):
            right.annotate("no value\nin the paper", (k + 0.2, 0.0), xytext=(0, 3),
                           textcoords="offset points", ha="center", va="bottom", fontsize=7,
                           color="0.4")  # fmt: skip
    right.set_xticks(x, [g.replace(", ", ",\n") for g in groups.index], fontsize=8)
    right.set(ylabel="share of the chassis losses [%]", title="Fig. 12 right with the band",
              ylim=(0, 1.1 * max(high.max(), groups["paper [%]"].max())))  # fmt: skip
    right.legend(fontsize=8)


def plot_slip_stiffness_study(
    ax,
    slip_ax,
    spread: pd.DataFrame,
    thirds: pd.DataFrame,
    *,
    per_degree: float,
    target: float,
    stiffness_at_target: float,
    radial_range: tuple[float, float],
) -> None:
    """Draw the tyre study of the gap attribution on two axes.

    Left: the groups' shares of the chassis losses over the slip-stiffness scaling (on
    the WLTC), each scaling labelled with its cornering stiffness per load. Right: the
    tyre-slip share over the scaling on the WLTC and on equal thirds (log axis), the
    paper's share, the scaling that reaches it, and the range of radial car tyres.

    Parameters
    ----------
    ax, slip_ax : matplotlib Axes
    spread, thirds : pandas.DataFrame
        Group shares [-] (columns of :data:`~chassis_lib.studies.tum2016.DISTRIBUTION_GROUPS`)
        indexed by the scaling [-], on the WLTC and re-weighted to equal thirds.
    per_degree : float
        Cornering stiffness per load of the unscaled tyre [1/deg].
    target : float
        The paper's slip share [-].
    stiffness_at_target : float
        The scaling at which the slip share is ``target`` [-].
    radial_range : tuple of float
        Cornering stiffness per load of radial car tyres, lower and upper end [1/deg].
    """
    radial_low_end, radial_high_end = radial_range
    apart = 100 * float((thirds["tyre slip"] - spread["tyre slip"]).abs().max())
    ticks = pd.Index([f"x {k:g}\n{100 * k * per_degree:.1f} %/deg" for k in spread.index])
    bars = stacked_bars(ax, (100 * spread).set_index(ticks), unit="%")
    ax.set(ylabel="share of the chassis losses [%]",
           xlabel="slip stiffness scaling, cornering stiffness per load",
           title="Fig. 12 right over the tyre's slip stiffness (WLTC)")  # fmt: skip
    ax.legend(bars.handles, bars.labels, fontsize=7, loc="lower left")
    slip_ax.semilogx(spread.index, 100 * spread["tyre slip"], "o-", ms=9, mfc="none", label="WLTC")
    label = f"equal thirds (on the WLTC curve: at most {apart:.2f} points apart)"
    slip_ax.semilogx(thirds.index, 100 * thirds["tyre slip"], "s--", ms=4, label=label)
    slip_ax.axhline(100 * target, color="k", ls="--", lw=1, label=f"paper: {100 * target:g} %")
    slip_ax.axvspan(radial_low_end / per_degree, radial_high_end / per_degree, color="tab:green",
                    alpha=0.15, label=f"radial car tyres ({100 * radial_low_end:g}-"
                    f"{100 * radial_high_end:g} %/deg)")  # fmt: skip
    slip_ax.axvline(stiffness_at_target, color="tab:red", lw=1,
                    label=f"{100 * target:g} % at x {stiffness_at_target:.2f}")  # fmt: skip
    slip_ax.set(xlabel="slip stiffness scaling", ylabel="tyre slip share [%]",
                title=f"which stiffness gives {100 * target:g} %")  # fmt: skip
    slip_ax.legend(fontsize=7)
    for a in (ax, slip_ax):
        a.grid(True, alpha=0.3)


# --- The component sub-models of Section 3.2 ---

_UM = 1e-6  # [m] per micrometre, the unit the brake's figures are drawn in
_DEG = 180 / np.pi  # [deg] per radian


def plot_bearing_loads(
    axes,
    cornering: WheelLoadCase,
    braking: WheelLoadCase,
    *,
    wheel_speed: float,
    friction_coefficient: float,
    speed_kmh: float,
) -> None:
    """Draw Fig. 2 / Eqs. 7-10 on three axes: the row loads over the cornering sweep, the
    row loads over the braking sweep, and the bearing's drag torque over both, with the
    power at ``wheel_speed`` [rad/s] (the vehicle speed ``speed_kmh`` [km/h], for the
    title) on a right axis. ``friction_coefficient`` [-] is named in the title."""
    corner, brake = cornering.loads, braking.loads
    a_y, a_x = cornering.acceleration, braking.acceleration
    ax = axes[0]
    ax.plot(a_y, corner.radial_outboard, label="radial, row 1 (outboard)")
    ax.plot(a_y, corner.radial_inboard, label="radial, row 2 (inboard)")
    ax.plot(a_y, corner.axial_outboard, "--", label="axial, row 1")
    ax.plot(a_y, corner.axial_inboard, "--", label="axial, row 2")
    ax.set(
        xlabel="lateral acceleration a_y [g] (< 0: left wheel outer)",
        ylabel="bearing load [N]",
        title="Eqs. 8-10: row loads, cornering",
    )
    ax.legend(fontsize=8)
    ax = axes[1]
    ax.plot(a_x, brake.radial_outboard, label="radial, row 1")
    ax.plot(a_x, brake.radial_inboard, label="radial, row 2")
    ax.plot(a_x, brake.axial_outboard, "--", label="axial, row 1")
    ax.set(
        xlabel="deceleration a_x [g]",
        ylabel="bearing load [N]",
        title="row loads, straight braking",
    )
    ax.legend(fontsize=8)
    ax = axes[2]
    ax.plot(a_y, corner.drag_torque, label="cornering (x: a_y)")
    ax.plot(a_x, brake.drag_torque, label="braking (x: a_x)")
    ax.set(
        xlabel="acceleration [g]",
        ylabel="drag torque T_R [N m]",
        title=f"Eq. 7 (mu_L = {friction_coefficient:g}); right axis: power at {speed_kmh:g} km/h",
    )
    right = ax.twinx()
    right.set_ylim(np.array(ax.get_ylim()) * wheel_speed)
    right.set_ylabel("power loss [W]")
    ax.legend(fontsize=8)
    for a in axes:
        a.grid(True, alpha=0.3)


def plot_joint_angles_and_efficiency(
    axes,
    shaft: DriveShaft,
    sweeps: ArticulationSweeps,
    angles,
    *,
    drive_torque: float,
    shaft_speed: float,
    speed_kmh: float,
    measured_at: float,
) -> None:
    """Draw Figs. 3-4 on three axes: both joints' articulation over the wheel travel,
    the outer joint's over the steer at three travels, and the joints' efficiency over
    ``angles`` [rad] at the reference point of Fig. 4 (assumed curves) and shifted to
    ``drive_torque`` [N m] and ``shaft_speed`` [rad/s] by Eqs. 13-14 (the vehicle speed
    ``speed_kmh`` [km/h] in the labels), with the angle of the measurements
    ``measured_at`` [rad] marked."""
    over_travel, travel, steer = sweeps.over_travel, sweeps.travel, sweeps.steer
    ax = axes[0]
    apart = float(np.abs(over_travel.inner - over_travel.outer).max()) * _DEG
    ax.plot(travel * 1e3, over_travel.inner * _DEG, lw=3, alpha=0.5, label="inner (tripod)")
    label = f"outer (ball), no steer: on the inner line\n(at most {apart:.2g} deg apart)"
    ax.plot(travel * 1e3, over_travel.outer * _DEG, "o--", ms=3, markevery=2, label=label)
    ax.set(
        xlabel="wheel travel [mm]",
        ylabel="articulation angle [deg]",
        title="Fig. 3 / Eqs. 11-12: over wheel travel",
    )
    ax.legend(fontsize=8)
    ax = axes[1]
    for level, outer in zip(sweeps.levels, sweeps.over_steer.outer, strict=True):
        ax.plot(steer * _DEG, outer * _DEG, label=f"outer, travel {level * 1e3:+.0f} mm")
    ax.set(
        xlabel="wheel steer angle [deg]",
        ylabel="outer joint angle [deg]",
        title="Fig. 3: over steer",
    )
    ax.legend(fontsize=8)
    ax = axes[2]
    for joint, style in (("tripod", "-"), ("ball", "--")):
        (line,) = ax.plot(
            angles * _DEG,
            100 * joint_efficiency(shaft, joint, angles),
            style,
            label=f"{joint}, T_0, n_0 (assumed Fig. 4)",
        )
        ax.plot(
            angles * _DEG,
            100 * joint_efficiency(shaft, joint, angles, drive_torque, shaft_speed),
            style,
            color=line.get_color(),
            alpha=0.5,
            lw=3,
            label=f"{joint}, {drive_torque:g} N m, {speed_kmh:g} km/h (Eq. 13/14)",
        )
    ax.axvline(measured_at * _DEG, color="0.5", lw=0.8, ls=":")
    ax.set(
        xlabel="articulation angle [deg]",
        ylabel="efficiency [%]",
        title="Fig. 4 (assumed curves) and Eqs. 13-14",
    )
    ax.legend(fontsize=7)
    for a in axes:
        a.grid(True, alpha=0.3)


def plot_transfer_function(axes, curves: TransferFunctionCurves) -> None:
    """Draw Fig. 7 on two axes: the transfer function loaded from zero on both sides
    with the Table 2 points (symmetric-log torque axis), and the load-unload-reload loop
    of the piston side (the hysteresis of the sliding seals). Overlaps in micrometres."""
    ax = axes[0]
    ax.plot(curves.overlap / _UM, curves.piston_side, label="piston side")
    ax.plot(curves.overlap / _UM, curves.finger_side, "--", label="finger side")
    ax.plot(curves.table2_overlap / _UM, curves.table2_torque, "ko", label="Table 2")
    ax.set_yscale("symlog", linthresh=1.0, linscale=0.6)  # linear below 1 N m, logarithmic above
    ax.set(
        xlabel="overlap [um]",
        ylabel="residual torque [N m] (log above 1)",
        ylim=(0.0, 1.5 * max(curves.piston_side.max(), curves.finger_side.max())),
        title="Fig. 7: transfer function (monotonic loading)",
    )
    ax.legend(loc="upper left")
    ax = axes[1]
    n = curves.loop_points
    path, loop = curves.loop_overlap, curves.loop_torque
    ax.plot(path[:n] / _UM, loop[:n], label="loading")
    ax.plot(path[n : 2 * n] / _UM, loop[n : 2 * n], lw=4, alpha=0.45, label="unloading")
    ax.plot(path[2 * n :] / _UM, loop[2 * n :], "k:", marker="o", ms=3, markevery=25,
            label="reloading: retraces the unloading line")  # fmt: skip
    ax.set(
        xlabel="overlap from the initial play [um]",
        ylabel="residual torque [N m]",
        title="hysteresis: the caliper slide grows the play",
    )
    ax.legend()
    for a in axes:
        a.grid(True, alpha=0.3)


def plot_disc_rotation(axes, study: DiscRotationStudy, *, pressure_bar: float) -> None:
    """Draw Figs. 6 and 8 on two axes: the residual torque over the first and the last
    disc rotation of ``study`` (both pads, each pad, and without the disc tilt), and the
    disc's lateral position at the three contact points of the pads against the pad
    faces over the last rotation, where crossed faces (a negative total play) are
    shaded. ``pressure_bar`` [bar], the application's pressure, is named in the title."""
    run, last, ppr = study.run, study.last, study.points_per_rotation
    turn = study.angles[last] * _DEG - 360 * (study.n_rotations - 1)
    ax = axes[0]
    ax.plot(study.angles[:ppr] * _DEG, run.torque[:ppr], color="0.6", label="first rotation")
    ax.plot(turn, run.torque[last], label=f"rotation {study.n_rotations} (settled)")
    ax.plot(turn, run.torque_piston[last], ":", label="piston-side pad")
    ax.plot(turn, run.torque_finger[last], ":", label="finger-side pad")
    ax.plot(turn, study.flat.torque[last], "--", label="no disc tilt")
    ax.set(
        xlabel="disc angle [deg]",
        ylabel="residual torque [N m]",
        title=f"Fig. 8 (model only): after {pressure_bar:g} bar, "
        f"T_res,x = {study.upright_torque_x:.0f} N m",
    )
    ax.legend(fontsize=8)
    ax = axes[1]
    for j, name in enumerate(("in-run", "middle", "out-run")):
        ax.plot(turn, run.lateral_position[last, j] / _UM, label=f"disc at {name} point")
    piston_face, finger_face = -run.play_inner[last] / _UM, run.play_outer[last] / _UM
    ax.plot(turn, piston_face, "k--", label="piston-pad face (-play): disc below it, contact")
    ax.plot(turn, finger_face, "k:", label="finger-pad face (+play): disc above it, contact")
    crossed = finger_face < piston_face
    if crossed.any():
        ax.fill_between(turn, finger_face, piston_face, where=crossed, color="tab:red", alpha=0.12,
                        label="faces crossed: total play < 0, both pads pressed")  # fmt: skip
    ax.set(
        xlabel="disc angle [deg]",
        ylabel="lateral position [um] (outboard +)",
        title="Figs. 6 and 8: disc and pad faces",
    )
    ax.legend(fontsize=8)
    for a in axes:
        a.grid(True, alpha=0.3)
