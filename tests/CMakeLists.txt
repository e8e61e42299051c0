include(GoogleTest)

# --- tier 1: the pure law and the soil tool, without the engine
add_executable(test_clay_law law/test_clay_law.cpp law/test_clay_parameters.cpp law/test_clay_timestep.cpp
                             law/test_clay_bending.cpp)
target_link_libraries(test_clay_law PRIVATE clay_law GTest::gtest_main)
target_compile_options(test_clay_law PRIVATE ${CLAY_WARNINGS})
# the parameter-table test reads docs/reference/model_clay.md
target_compile_definitions(test_clay_law PRIVATE CLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_clay_law TEST_PREFIX "law." PROPERTIES LABELS unit)

add_executable(test_soil soil/test_soil_regressions.cpp)
target_link_libraries(test_soil PRIVATE clay_soil GTest::gtest_main)
target_compile_options(test_soil PRIVATE ${CLAY_WARNINGS})
gtest_discover_tests(test_soil TEST_PREFIX "soil." PROPERTIES LABELS unit)

set(PY ${Python3_EXECUTABLE})
add_test(NAME soil.cli COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/soil/test_clay_soil_cli.py
                               $<TARGET_FILE:clay-soil>)
add_test(NAME soil.committed_states_are_current
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/make-soil-states.sh --check $<TARGET_FILE:clay-soil>)

# --- tiers 2 and 3: liggghts-clay on tiny decks, compared with the pure law
set(ENGINE ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/engine/engine_cases.py --exe $<TARGET_FILE:liggghts-clay>
    --replay $<TARGET_FILE:clay-law-replay>)
foreach(case restitution rolling bending growth pull_apart shear wall wall_check_types restart bad_input timestep_limit defaults_only
             unequal_spheres)
  add_test(NAME engine.${case} COMMAND ${ENGINE} ${case})
endforeach()
add_test(NAME engine.pull_apart_2ranks COMMAND ${ENGINE} pull_apart --np 2)
add_test(NAME engine.ranks_1_vs_2 COMMAND ${ENGINE} ranks)
add_test(NAME engine.own_loop COMMAND ${ENGINE} own_loop)
set_tests_properties(engine.pull_apart_2ranks engine.ranks_1_vs_2 engine.own_loop PROPERTIES PROCESSORS 2)

# --- tier 3: the demo deck, serial and on 2 ranks
add_test(NAME decks.column_1_and_2_ranks
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/column_check.py $<TARGET_FILE:liggghts-clay>)
set_tests_properties(decks.column_1_and_2_ranks PROPERTIES PROCESSORS 2)

# --- calibration (identifiability on a coarse specimen) and its SLURM dry run
add_test(NAME calibration.identifiability
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/calibration_identifiability.py $<TARGET_FILE:liggghts-clay>)
set_tests_properties(calibration.identifiability PROPERTIES PROCESSORS 2)
# its own time limit: 431-463 s on a quiet host of this kind, 841 s on the slowest one measured
# (2026-12-17: the same bed's pair time 1.9 times the first host's, bench/README.md), within 7 % of
# the suite's 900 s default (scripts/test.sh); a timeout there would fail a correct calibration
# (those times with six rounds of candidates; five since, a sixth fewer candidates)
set_tests_properties(calibration.identifiability PROPERTIES TIMEOUT 1800)
add_test(NAME postprocess.pure_functions COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_postprocess_units.py)
add_test(NAME postprocess.interfaces_agree_with_the_decks
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_interfaces.py)
add_test(NAME calibration.states_driver_unit COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_calibrate_states.py)
add_test(NAME calibration.joint_unit COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_joint_calibration.py)
add_test(NAME tillage.report_judges_against_the_seed_spread
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_report.py)
add_test(NAME tillage.report_magnitudes_bed_and_before_after
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_magnitudes.py)
add_test(NAME tillage.targeted_experiments
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_experiments.py)
add_test(NAME tillage.study_status COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_status.py)
add_test(NAME tillage.restore_published_cases COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_restore.py)
add_test(NAME tillage.fullscale_study_script COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_fullscale_study.py)
add_test(NAME postprocess.package_layout COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_package_layout.py)
add_test(NAME postprocess.cli_input_checked_first
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_cli_entry_points.py $<TARGET_FILE:clay-soil>
                 $<TARGET_FILE:liggghts-clay>)
add_test(NAME postprocess.scripts_check_settings_first
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_script_inputs.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME calibration.slurm_dry_run COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/calibration_slurm_dry_run.py)

# --- tillage: tool meshes; a tiny bin and short pulls (physical sense, resume)
add_test(NAME tillage.tool_meshes COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/tools_meshes.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME tillage.slurm_dry_run COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/tillage_slurm_dry_run.py)
add_test(NAME tillage.small_bin_pulls_and_resume
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/tillage_small.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME decks.ucs_prepare_and_compress_in_one_run
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/ucs_one_run.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME decks.press_runs_out_is_an_error
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/press_runs_out.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME decks.press_options
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/press_options.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME decks.soilbin_length_factor
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/soilbin_length.py $<TARGET_FILE:liggghts-clay>)
add_test(NAME decks.timestep_fragment
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/timestep_fragment.py $<TARGET_FILE:liggghts-clay>)

# --- lab tests: the direct shear box on a coarse specimen, serial and on 2 ranks
add_test(NAME decks.shear_box_1_and_2_ranks
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/shear_box_check.py $<TARGET_FILE:liggghts-clay>)
set_tests_properties(decks.shear_box_1_and_2_ranks PROPERTIES PROCESSORS 2)

# --- lab tests: the triaxial cell on a coarse specimen, serial and on 2 ranks
add_test(NAME decks.triaxial_1_and_2_ranks
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/decks/triaxial_check.py $<TARGET_FILE:liggghts-clay>)
set_tests_properties(decks.triaxial_1_and_2_ranks PROPERTIES PROCESSORS 2 LABELS "decks;slow" COST 200)

# --- the docs: every link and path resolves, nothing points outside the repository
add_test(NAME docs.links_resolve COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py)
# docs/tutorial.md's commands as written (clay-soil, a blade, a deck from scratch, mpirun on 2
# ranks, the plot, the ParaView picture), so that the page cannot rot
add_test(NAME docs.tutorial_runs COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/docs/tutorial_runs.py)
set_tests_properties(docs.tutorial_runs PROPERTIES PROCESSORS 2 LABELS decks DEPENDS liggghts-clay)

# --- ParaView: postprocess/paraview_case.py renders a tiny case offscreen
add_test(NAME paraview.case_picture
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview_case_check.py $<TARGET_FILE:liggghts-clay>)

# --- labels, so that the suite can be run in pieces: ctest -L unit (seconds),
# -L engine (the adapter against the law), -L decks (the decks and the
# workflow), -LE slow (all but the runs of a minute or more)
set_tests_properties(soil.cli soil.committed_states_are_current calibration.states_driver_unit calibration.joint_unit
                     postprocess.pure_functions postprocess.interfaces_agree_with_the_decks
                     calibration.slurm_dry_run tillage.slurm_dry_run tillage.report_judges_against_the_seed_spread
                     tillage.report_magnitudes_bed_and_before_after
                     tillage.targeted_experiments tillage.study_status tillage.restore_published_cases
                     docs.links_resolve postprocess.package_layout postprocess.cli_input_checked_first
                     postprocess.scripts_check_settings_first
                     PROPERTIES LABELS unit)
foreach(case restitution rolling bending growth pull_apart shear wall wall_check_types restart bad_input timestep_limit defaults_only
             unequal_spheres)
  set_tests_properties(engine.${case} PROPERTIES LABELS engine)
endforeach()
set_tests_properties(engine.pull_apart_2ranks engine.ranks_1_vs_2 engine.own_loop PROPERTIES LABELS engine)
set_tests_properties(calibration.identifiability tillage.tool_meshes decks.timestep_fragment
                     tillage.fullscale_study_script
                     decks.soilbin_length_factor
                     decks.press_runs_out_is_an_error decks.press_options paraview.case_picture
                     PROPERTIES LABELS decks)
set_tests_properties(decks.column_1_and_2_ranks decks.shear_box_1_and_2_ranks
                     tillage.small_bin_pulls_and_resume decks.ucs_prepare_and_compress_in_one_run
                     PROPERTIES LABELS "decks;slow")

# the long runs start first (ctest -j schedules by COST; a fresh build has no
# timings of its own): started last, the 9-minute identifiability test alone set
# the suite's wall time (seconds measured on 2 cores, 2026-12-16)
set_tests_properties(calibration.identifiability PROPERTIES COST 560)
set_tests_properties(tillage.small_bin_pulls_and_resume PROPERTIES COST 250)
set_tests_properties(decks.shear_box_1_and_2_ranks PROPERTIES COST 215)
set_tests_properties(decks.column_1_and_2_ranks PROPERTIES COST 130)
set_tests_properties(docs.tutorial_runs PROPERTIES COST 90)

# the Python tests import the workflow package (postprocess/clay_workflow), the shared checks
# (tests/support) and the mesh tools (meshes/) from PYTHONPATH, never by editing sys.path
get_property(clay_script_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${clay_script_tests} PROPERTIES ENVIRONMENT
  "PYTHONPATH=${CMAKE_SOURCE_DIR}/postprocess:${CMAKE_CURRENT_SOURCE_DIR}/support:${CMAKE_SOURCE_DIR}/meshes")
