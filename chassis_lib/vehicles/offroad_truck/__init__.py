"""The off-road truck of stefanow2025: its parameters (Table 1), its steady state and its
time loop, one module each:

* :mod:`.parameters`: Table 1 (:func:`load_truck`);
* :mod:`.case`: one operating point validated, and the state both solvers report
  (:class:`TruckState`, extended by :class:`TruckOperatingPoint` and
  :class:`TruckSimulation`);
* :mod:`.steady`: the steady state solved directly, its maps, the locked state and the
  optimal torque bias;
* :mod:`.simulation`: the time-stepping simulation and its speed controller.

Everything public is importable from this package, as before the split.

The time-domain result (:class:`TruckSimulation`) follows the contract of
:mod:`chassis_lib.ledger` (``series`` indexed by time, ``ledger`` a
:class:`~chassis_lib.ledger.Ledger`, ``record_interval``); a steady operating point has
its ledger in powers (``TruckOperatingPoint.ledger``, ``unit="W"``). The migration note
of :mod:`chassis_lib.ledger` lists the renamed channels, series columns and attributes.

References
----------
.. [1] D. Stefanow, "The Impact of Transfer Case Parameters on the Tractive Efficiency
   of Heavy Off-Road Vehicles", Sustainability 17(19), 8586, 2025,
   doi:10.3390/su17198586.
"""

from chassis_lib.vehicles.offroad_truck.case import TruckState
from chassis_lib.vehicles.offroad_truck.parameters import TRUCK_FILE, TruckParameters, load_truck
from chassis_lib.vehicles.offroad_truck.simulation import SpeedController, TruckSimulation, simulate
from chassis_lib.vehicles.offroad_truck.steady import (
    LOSS_CHANNELS,
    MODES,
    LockedState,
    SteadyStateError,
    TruckOperatingPoint,
    clear_caches,
    locked_state,
    optimal_torque_bias,
    paper_efficiencies,
    steady_state,
    steady_state_map,
    torque_bias_lock_range,
)

__all__ = [
    "LOSS_CHANNELS",
    "MODES",
    "TRUCK_FILE",
    "LockedState",
    "SpeedController",
    "SteadyStateError",
    "TruckOperatingPoint",
    "TruckParameters",
    "TruckSimulation",
    "TruckState",
    "clear_caches",
    "load_truck",
    "locked_state",
    "optimal_torque_bias",
    "paper_efficiencies",
    "simulate",
    "steady_state",
    "steady_state_map",
    "torque_bias_lock_range",
]
