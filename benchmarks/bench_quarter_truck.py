"""Quarter-truck simulation of centramatic: one 2-h axle run against baselines.

Times :func:`chassis_lib.vehicles.quarter_truck.simulate` for one drive wheel end over the
report's scenario (57.5 mph, 2 h, 30 % damping degradation, 8 + 2 oz imbalance, no
balancer; RK4 at 128 steps per wheel revolution, about 7.4 million steps if every one were
stepped) and, in the same run, two baselines: the closed-form static work
(:func:`~chassis_lib.vehicles.quarter_truck.static_work`) and a fully stepped 60 s run.
The target is one axle's 2-h work in a few seconds. Also prints, once, the 2-h run stepped
throughout (no periodic-steady-state shortcut) and the truck totals. Run with
``.venv/bin/python benchmarks/bench_quarter_truck.py``.
"""

from __future__ import annotations

import time

from timing import median_seconds, report  # benchmarks/timing.py, beside this script

from chassis_lib.vehicles.quarter_truck import (
    load_quarter_truck,
    savings,
    simulate,
    static_work,
    truck_work,
)

TRUCK = load_quarter_truck()
RUN = {"speed": TRUCK.speed, "duration": TRUCK.duration, "balancer": False}
TARGET = 3.0  # s per 2-h axle run


def main() -> None:
    """Time the runs and print medians, ratios and the reproduced totals."""
    run = median_seconds(lambda: simulate("drive", **RUN), repeat=5)
    closed = median_seconds(
        lambda: static_work("drive", speed=TRUCK.speed, duration=TRUCK.duration, balancer=True)
    )
    short = median_seconds(
        lambda: simulate("drive", **{**RUN, "duration": 60.0}, extrapolate=False), repeat=5
    )
    report("simulate drive 2 h (steady-state shortcut)", run, closed, "static_work closed form")
    report("simulate drive 2 h (steady-state shortcut)", run, short, "60 s stepped throughout")
    result = simulate("drive", **RUN)
    print(
        f"2-h run: median {run:.3f} s (target <= {TARGET:g} s: "
        f"{'met' if run <= TARGET else 'MISSED'}); {result.method}"
    )
    start = time.perf_counter()
    full = simulate("drive", **RUN, extrapolate=False)
    elapsed = time.perf_counter() - start
    print(
        f"2-h run stepped throughout: {elapsed:.2f} s (once), input work differs from the "
        f"shortcut by {(result.input_work - full.input_work) / full.input_work:.1e} (relative); "
        f"ledger residuals {result.ledger_residual:.1e} / {full.ledger_residual:.1e}"
    )
    start = time.perf_counter()
    without = truck_work(TRUCK.speed, TRUCK.duration, False)
    with_ = truck_work(TRUCK.speed, TRUCK.duration, True)
    elapsed = time.perf_counter() - start
    print(
        f"truck (10 wheel ends, both cases, 6 runs) in {elapsed:.2f} s: W_o = "
        f"{without.total_kwh:.3f} kWh, W_n = {with_.total_kwh:.3f} kWh, saving "
        f"{100 * savings(without, with_):.3f} % (report: 170.833, 167.222 kWh, 2.11 %)"
    )


if __name__ == "__main__":
    main()
