"""LIGGGHTS-Clay's workflow in Python: everything between the decks and the results.

Four rooms, each importing only the rooms below it (study -> tillage -> lab -> io), so that a
module is read after the ones it uses:

  io/       reading and running: where the repository's parts are (paths), soil fragments and
            deck variables (deck_io), the names decks and Python share (interface), VTK dumps
            (vtk_io), running liggghts-clay serially or under mpirun (liggghts)
  lab/      the virtual lab tests and the calibration: unconfined compression (ucs, ucs_plot),
            direct shear (shear, shear_box), packing density and coordination (packing), the
            calibration to a UCS curve (calibration) and of the paper's soil states
            (calibration_states), the contact law's cycle and the cohesive-column demo plots
  tillage/  one pull: its metrics (metrics: steady-window draft, disturbed area, specific draft),
            how far it lifted the bed (bed_lift), McKyes' and ASABE D497's drafts (analytical),
            its ParaView picture (paraview_render)
  study/    many pulls: the cases and their folders (matrix), the findings judged against the
            seed spread (findings), the targeted experiments, the report and its plots, progress
            and ETA (status), restore and publish, SLURM arrays, the runner that drives them all,
            and the benchmark tables (mass_scale_table, timestep_table)

The scripts in postprocess/ are the command-line entry points (each has --help); the pure
functions are unit-tested in tests/python/ (ctest -L unit).
"""
