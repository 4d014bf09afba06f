"""The studies of the three papers: the sweeps, tables and comparisons the notebooks call.

The layer between the models and the figures (data -> params -> phenomena -> vehicles ->
studies -> viz): these modules run the models of :mod:`chassis_lib.vehicles` and the
phenomena, and draw nothing; :mod:`chassis_lib.viz` draws their results.

stefanow2025
    The one-at-a-time sensitivity of Fig. 5 and the cut over the torque bias of the
    off-road truck.
centramatic
    The quarter truck's ledger table, savings sweeps, rolling-radius readings, the
    linear check and the wheel-end runs of Figs. 10-11.
centramatic_fleet
    The executive summary's fleet economics: fuel, money and emissions saved.
tum2016
    The two-track studies: the drives of Figs. 12-13, the saving potentials, the gap
    attribution and the explorer's response surface.
tum2016_verification
    The two-track model's own checks: the ISO 4138 circle and ISO 7401 step steer, the
    toe and left/right checks, the step study and the road inputs of Fig. 11, with their
    scorecards.
comparison
    The three papers' vehicles on one ledger: each channel group as a share of the energy
    put in, per km and per tonne-km, and tum2016's rolling-resistance lever on the truck.
"""
