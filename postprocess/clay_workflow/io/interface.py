"""The names the decks write and postprocess/ reads: the one place on the Python side where
they are spelled. tests/python/test_interfaces.py reads the decks and fails when a deck and
this file disagree (a CSV column, an info-file variable, a fragment variable, the fix-ID
prefix); the readers check what they read against it and name the file when it differs.
"""

# CSV files: the 'title' of the deck's fix print, column by column
CSV_COLUMNS = {
    # input/tillage/pull.liggghts: one row every dxOut of travel (forces on the tool, N)
    "forces": ("step", "time_s", "displacement_m", "draft_N", "vertical_N", "lateral_N"),
    # input/ucs/ucs_compress.liggghts
    "ucs_raw": ("axial_strain", "axial_stress_kPa", "platen_force_N", "time_s"),
    # input/shearbox/shearbox_shear.liggghts
    "shear_raw": ("shear_displacement_m", "shear_stress_kPa", "normal_stress_kPa", "specimen_top_m", "time_s"),
    # input/demo/column.liggghts
    "column": ("time_s", "centre_of_mass_height_m", "fraction_outside_mould"),
    # input/triaxial/triaxial_test.liggghts (stresses in kPa, compression positive)
    "triaxial_raw": ("axial_strain", "deviator_kPa", "volumetric_strain", "sigma1_kPa", "sigma_x_kPa",
                     "sigma_y_kPa", "time_s"),
}
# which deck writes each CSV (for the error that names it, and for the test)
CSV_WRITERS = {"forces": "input/tillage/pull.liggghts", "ucs_raw": "input/ucs/ucs_compress.liggghts",
               "shear_raw": "input/shearbox/shearbox_shear.liggghts", "column": "input/demo/column.liggghts",
               "triaxial_raw": "input/triaxial/triaxial_test.liggghts"}

# input/soilbin/soilbin.liggghts -> OUT/bins/<bin>/soilbin_info.liggghts (m, s, Pa, counts)
BIN_INFO = ("binL", "binW", "binScale", "soilSurface", "binDt", "binParticles", "binSeed",
            "binCompactionUpper", "binCompactionLower", "binPressedDensityUpper", "binPressedDensityLower",
            "binMinRadius", "binTopMeanRadius", "binMaxRadius", "binX0", "binX1", "binY0", "binY1",
            "binSoil")  # binSoil: the soil fragment the bin was built from (a path; the pull's default)
BIN_INFO_WRITER = "input/soilbin/soilbin.liggghts"

# input/tillage/pull.liggghts -> OUT/cases/<case>/pull_start.liggghts
PULL_START = ("pullStartStep", "pullDt", "pullToolStartX", "pullToolY", "pullMassScale")
PULL_START_WRITER = "input/tillage/pull.liggghts"

# the soil fragment (clay-soil --liggghts, input/soils/): the variables postprocess/ reads
FRAGMENT_VARIABLES = ("clayDensityUpper", "clayDensityLower", "clayPackingPorosity", "clayYoungsUpper",
                      "clayStiffnessFactor", "clayCohesionUpperKPa", "clayCohesionLowerKPa",
                      "clayFrictionAngleUpperDeg", "clayFrictionAngleLowerDeg", "clayUcsUpperKPa",
                      "clayPanTop")
# what a calibrated fragment (input/soils/calibrated/) adds: the state's compaction stress
# per layer, Pa, which input/common/compaction.liggghts presses every deck's soil to
CALIBRATED_VARIABLES = ("clayCompactionStressUpper", "clayCompactionStressLower")
CALIBRATED_WRITER = "postprocess/clay_workflow/lab/calibration_states.py"
# what an option fragment (input/soils/options/) may set, each with its decks' default: bonds that
# resist bending (clayBending, input/common/contact_model.liggghts) and the bonds of a test as
# its preparation left them (clayTestBondGrowth, input/common/test_bonds.liggghts)
OPTION_VARIABLES = ("clayBending", "clayTestBondGrowth")
# what input/common/contact_model.liggghts makes of them for every deck: the contact model's words
DECK_VARIABLES = ("clayContact",)
# the first line of a stand-in in input/soils/calibrated/: a state that could not be calibrated
# (docs/calibration.md), its uncalibrated fragment under this header with the reason, so that
# the paper's matrix runs with every state; it carries no compaction stress (its bins are
# pressed as an uncalibrated fragment's), and the runner's summaries and report mark its cases
STANDIN_HEADER = "# soil state NOT CALIBRATED"
# the prefix of the fragment's property fixes, as the fragment states it (clayFixPrefix)
FIX_PREFIX_VARIABLE = "clayFixPrefix"
