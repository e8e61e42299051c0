"""LIGGGHTS-Clay's workflow in Python: everything between the decks and the results.

Reading what the decks write:
  paths        where the repository's parts are
  deck_io      soil fragments (clay-soil's variables and property matrices), deck variables,
               the soil bin's and the pull's info files
  vtk_io       particles of a LIGGGHTS VTK dump
  liggghts     running liggghts-clay (serial or under mpirun)
Lab tests and calibration:
  ucs          unconfined compression: the curve, the peak, E50, q_u of Mohr-Coulomb
  shear        direct shear: the curve, peak and residual, the Mohr-Coulomb fit
  shear_box    runs the shear box at several normal stresses
  calibration  fits model parameters to a UCS curve or to a peak and E50
  calibration_states  calibrates the paper's soil states and checks them on the shear box
  packing      bulk density, porosity, coordination number
Tillage:
  analytical   McKyes' earthmoving equation and ASABE D497 drafts
  tillage      the metrics of one pull (steady-window draft, disturbed area)
  runner       the paper's matrix: bins, pulls, metrics, report (resumable, SLURM)
  slurm        the runner's SLURM job arrays
  report       the runner's report.md and comparison plot
Plots and tables: ucs_plot, column_plot, contact_law_plot, mass_scale_table, timestep_table.

The scripts in postprocess/ are the command-line entry points (each has --help); the pure
functions are unit-tested in tests/python/ (ctest -L unit).
"""
