"""Compile the project's numba kernels into their on-disk caches, once, before the
parallel work of ``make test``.

Every kernel is ``@njit(cache=True)``: the first process that calls it compiles it and
writes the machine code beside the source (``__pycache__/*.nbi``, ``*.nbc``); every later
process loads it in about a second. On a fresh clone the cache is empty, and ``make test``
starts many processes at once (two pytest workers, each notebook's kernel and its sweep's
worker processes, JupyterLab's kernels): those that meet a kernel before anyone has
written it all compile it themselves. The stefanow2025 steady-state solver and the
tum2016 two-track loop take about half a minute of CPU each to compile, so a fresh clone
paid for each of them three or four times.

This script calls each model once with a small case, each in a process of its own and
two at a time (the two slow ones first), so that each kernel is compiled exactly once,
by one process, and everything after it loads the cache. It checks no result: the tests
do. Run it as ``python tools/compile_kernels.py`` (``make test`` does, beside the book
build); with a warm cache it only loads the kernels (a few seconds).
"""

from __future__ import annotations

import multiprocessing
import sys
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor


def stefanow2025_steady_state() -> None:
    """The truck's steady-state solver: maps (FWD, RWD and transfer points), the locked
    state and the optimal torque bias (stefanow2025 Section 2.2)."""
    from chassis_lib.soil import load_soil
    from chassis_lib.vehicles.offroad_truck import (
        locked_state,
        optimal_torque_bias,
        steady_state,
        steady_state_map,
    )

    sand = load_soil("sand")
    # one point at a time (its own entry points; a load ratio the map below does not share,
    # so that its group state is not taken from the map's)
    for bias in (0.0, 0.3, 1.0):
        steady_state(sand, mu_d=0.1, torque_bias=bias, load_ratio=0.4, drawbar_pull=10_000.0)
    steady_state_map(
        {"soil": [sand], "load_ratio": [0.5], "mu_d": [0.0, 0.1], "torque_bias": [0.0, 0.3, 1.0]},
        outputs=["tractive_efficiency", "mode"],
        fixed={"drawbar_pull": 10_000.0},
    )
    locked_state(sand, load_ratio=0.5, drawbar_pull=10_000.0)
    optimal_torque_bias(sand, load_ratio=0.5, drawbar_pull=10_000.0)


def stefanow2025_time_loop() -> None:
    """The truck's time-stepping loop with its speed controller (Section 2.3)."""
    from chassis_lib.vehicles.offroad_truck import simulate

    simulate(
        "sand", mu_d=0.05, torque_bias=0.5, load_ratio=0.5, drawbar_pull=10_000.0,
        t_end=0.05, progress=False,
    )  # fmt: skip


def tum2016_two_track() -> None:
    """The two-track vehicle's time loop with every loss model, on a rough road (one array
    type per argument whatever the drive: chassis_lib.vehicles.two_track._run)."""
    from chassis_lib.road import iso8608_profile, load_cycle
    from chassis_lib.vehicles.two_track import load_vehicle, simulate

    cycle = load_cycle("wltc_class3").split("phase")["low"]
    road = iso8608_profile("B", 500.0, 0.05, 3, track_width=1.4)
    simulate(load_vehicle("visio_m"), cycle, road, progress=False)


def tum2016_magic_formula() -> None:
    """The Magic Formula's steady-state, relaxation and radii kernels."""
    from chassis_lib.tire.magic_formula import (
        load_tyre,
        magic_formula,
        relaxation_lengths,
        tyre_radii,
    )

    tyre = load_tyre("mf_185_80R14")
    magic_formula(tyre, [3000.0, 4000.0], [0.0, 0.05], [0.0, 0.02])
    relaxation_lengths(tyre, [3000.0, 4000.0])
    tyre_radii(tyre, [3000.0, 4000.0])


def centramatic_quarter_truck() -> None:
    """The quarter truck's time loop, with and without the balancer."""
    from chassis_lib.vehicles import quarter_truck

    for balancer in (False, True):
        quarter_truck.simulate("drive", speed=25.7, duration=1.0, balancer=balancer)


#: The slow two first, so that they run side by side from the start.
KERNELS: tuple[Callable[[], None], ...] = (
    stefanow2025_steady_state,
    tum2016_two_track,
    stefanow2025_time_loop,
    centramatic_quarter_truck,
    tum2016_magic_formula,
)


def _timed(task: Callable[[], None]) -> tuple[str, float]:
    start = time.process_time()
    task()
    return task.__name__, time.process_time() - start


def main() -> int:
    start = time.perf_counter()
    # spawn: each process starts from nothing, as a notebook kernel or a pytest worker does
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=context) as pool:
        for name, seconds in pool.map(_timed, KERNELS):
            print(f"compile_kernels: {name} ready ({seconds:.1f} CPU s)")
    print(f"compile_kernels: every kernel is in the cache ({time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
