"""Views of the models for readers: widget explorers and interactive figures.

The top layer of the library (data -> params -> phenomena -> vehicles -> studies ->
viz): these modules import the models and are imported by none of them.

explorer
    :func:`~chassis_lib.viz.explorer.image_explorer`, ipywidgets controls above a
    matplotlib figure updated in place (Jupyter), and
    :func:`~chassis_lib.viz.explorer.fit_limits`, axis limits that fit the data: the
    generic helpers every paper's explorer uses.
interactive
    :func:`~chassis_lib.viz.interactive.case_slider_figure`, precomputed cases behind a
    slider with values on hover, as a plotly figure that works in the static book
    without a kernel.
maps
    Colour maps of a sweep table and the lock area of the transfer case.
paper_figures
    The interactive figures of the three papers' main figures.
stefanow2025, centramatic, tum2016
    Each paper's static figures and widget explorer, drawing what
    :mod:`chassis_lib.studies` computes.
tum2016_verification
    The figures of :mod:`chassis_lib.studies.tum2016_verification`.
comparison
    The three vehicles' ledgers side by side (:mod:`chassis_lib.studies.comparison`).

ipywidgets and plotly are imported only where they are used, so the models do not need
them.
"""
