find_package(GTest REQUIRED)
file(GLOB CAPSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT TARGET capsim_render)
  list(FILTER CAPSIM_TEST_SOURCES EXCLUDE REGEX "render_[^/]*_test\\.cpp$")
endif()
# tests/oracle/: the reference oracle (O(N^2), serial) that oracle_test.cpp compares the fast path with.
file(GLOB CAPSIM_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.cpp)
add_executable(capsim_tests ${CAPSIM_TEST_SOURCES} ${CAPSIM_ORACLE_SOURCES})
target_include_directories(capsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capsim_tests PRIVATE capsim_core GTest::gtest GTest::gtest_main)
if(TARGET capsim_render)
  target_link_libraries(capsim_tests PRIVATE capsim_render)
endif()
target_compile_definitions(capsim_tests PRIVATE CAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                CAPSIM_BINARY="$<TARGET_FILE:capsim>")
include(GoogleTest)
# The long physics runs (each over ~8 s in Release, 5-10 x that sanitized) carry the label `slow`, which
# the sanitizer pass of scripts/test leaves out (paper/DEVIATIONS.md D34); every other case runs in both.
set(CAPSIM_SLOW_CASES
    PlateModels.* ForceDrive.* Settling.* DisplacementDrive.PlateMovesAtExactlyTheSetSpeed
    Dynamics.SameInput* Dynamics.UndampedSpring* Dynamics.FilledCapsule* Dynamics.InternalForces*
    HardCases.Stiffest* HardCases.FluidJetting* HardCases.SoundSpeed* HardCases.ThreeTimes* HardCases.PlateAtTen*
    DesignCommand.RecoversTheYoungsModulusOfAForwardRun CouplingEnergy.* Respa.EnergyError*)
list(JOIN CAPSIM_SLOW_CASES ":" CAPSIM_SLOW_FILTER)
gtest_discover_tests(capsim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${CAPSIM_SLOW_FILTER}"
                     PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
gtest_discover_tests(capsim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${CAPSIM_SLOW_FILTER}"
                     PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS "slow")

# capsim against LAMMPS (Debian's lmp) on the empty shell: scripts/lammps_crosscheck.py states the tolerance.
find_program(LAMMPS_EXECUTABLE lmp)
if(LAMMPS_EXECUTABLE)
  add_test(NAME lammps_crosscheck
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/lammps_crosscheck.py --check
                   --capsim $<TARGET_FILE:capsim> --lmp ${LAMMPS_EXECUTABLE})
  set_tests_properties(lammps_crosscheck PROPERTIES LABELS "lammps;slow")
  # The sphere_quad shell's bonds, each its own r0, exported: every atom at rest in LAMMPS (a few seconds).
  add_test(NAME lammps_sphere_quad_rest
           COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/lammps_sphere_quad_rest_test.py
                   $<TARGET_FILE:capsim> ${LAMMPS_EXECUTABLE})
  set_tests_properties(lammps_sphere_quad_rest PROPERTIES LABELS "lammps")
endif()

# capsim against LAMMPS's SPH package on the filled capsule (scripts/lammps_filled_crosscheck.py states the
# tolerance). Needs the lmp that scripts/build_lammps builds (scripts/setup runs it; Debian's has no SPH):
# $LAMMPS_DIR/build/lmp or build-lammps/build/lmp, looked for at configure time.
find_program(LAMMPS_SPH_EXECUTABLE lmp PATHS $ENV{LAMMPS_DIR}/build ${PROJECT_SOURCE_DIR}/build-lammps/build
             NO_DEFAULT_PATH)
if(LAMMPS_SPH_EXECUTABLE)
  add_test(NAME lammps_filled_crosscheck
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/lammps_filled_crosscheck.py --check
                   --capsim $<TARGET_FILE:capsim> --lmp ${LAMMPS_SPH_EXECUTABLE})
  set_tests_properties(lammps_filled_crosscheck PROPERTIES TIMEOUT 600 LABELS "lammps;slow")
else()
  message(STATUS "no SPH-enabled lmp (scripts/build_lammps): lammps_filled_crosscheck not added")
endif()

# The generated docs (docs/config.md, docs/file-format.md) as committed: regenerated and compared.
add_test(NAME generated_docs COMMAND ${CMAKE_COMMAND} -DCAPSIM=$<TARGET_FILE:capsim> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_docs.cmake)

# run.xdmf against run.h5, as ParaView's reader sees them.
add_test(NAME xdmf_consistency COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_consistency_test.py
                                       $<TARGET_FILE:capsim>)

# An independent H5MD reader (MDAnalysis, Debian python3-mdanalysis) reads run.h5: the H5MD 1.1 structure, then
# the positions, velocities and time of every frame against capsim's own reader.
add_test(NAME h5md_mdanalysis COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/h5md_mdanalysis_test.py
                                      $<TARGET_FILE:capsim>)

# ParaView's own XDMF reader (Debian paraview + python3-paraview, pvpython offscreen) opens run.xdmf: every frame,
# time, particle and point array, positions and velocities equal to run.h5. Skipped where pvpython is missing.
add_test(NAME paraview_xdmf COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/paraview_xdmf_test.py
                                    $<TARGET_FILE:capsim>)
set_tests_properties(paraview_xdmf PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# A real kill -9 in the middle of a run, then capsim run --restart: bit-exact end state.
add_test(NAME restart_kill COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_kill_test.py
                                   $<TARGET_FILE:capsim>)
set_tests_properties(restart_kill PROPERTIES LABELS "slow")

# SIGKILL at 48 moments inside and between file writes (strace injects it at the N-th system call): every
# restart ends bit for bit in the uninterrupted state.
add_test(NAME crash_consistency COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/crash_consistency_test.py
                                        $<TARGET_FILE:capsim>)
set_tests_properties(crash_consistency PROPERTIES TIMEOUT 900 LABELS "slow")

# The binary's provenance: the fingerprint script on a copied tree, `capsim provenance` against readelf and
# git, and the provenance a run writes into summary.json, run.h5 and checkpoint.h5.
add_test(NAME provenance COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/provenance_test.py
                                 $<TARGET_FILE:capsim> ${PROJECT_SOURCE_DIR})

# A full disk at any moment: ENOSPC (and EIO) injected by strace at 16 moments spread over the pwrite64,
# write, fsync and rename calls of a QUICK run, then at every such call of render, analyze, export-lammps and
# bench --json -o; exit 3 with "no space left", nothing half written, the restart bit for bit; then a real
# 1 MiB tmpfs where mounting one is allowed (47-353 s measured on the shared 2 cores: slow).
add_test(NAME disk_full COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.py $<TARGET_FILE:capsim>)
set_tests_properties(disk_full PROPERTIES TIMEOUT 900 LABELS "slow")

# The output-folder contract: refusals, the lock, --overwrite, unwritable files (exit 3).
add_test(NAME output_folder COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_test.py
                                    $<TARGET_FILE:capsim>)

# Beyond the paper at the reduced resolution: the empty shells against Reissner, the filled capsules against
# the membrane model and the diameter series beside reference_data/experiments.tsv, each point a run
# (134 s of CPU measured on the shared machine; docs/theory.md).
add_test(NAME paper_experiments_quick
         COMMAND make -C ${PROJECT_SOURCE_DIR}/paper QUICK=1 CAPSIM=$<TARGET_FILE:capsim> -j2 experiments)
set_tests_properties(paper_experiments_quick PROPERTIES TIMEOUT 1500 LABELS "paper;slow")

# The paper stage end to end at the reduced resolution (all figures, tables, report).
add_test(NAME paper_quick COMMAND make -C ${PROJECT_SOURCE_DIR}/paper QUICK=1 CAPSIM=$<TARGET_FILE:capsim> -j2 all)
set_tests_properties(paper_quick PROPERTIES TIMEOUT 1500 FIXTURES_SETUP paper_quick_stage LABELS "paper;slow")

# Its tables and claims against the committed reference (paper/reference/quick/), value by value within
# the noise floor of each (DEVIATIONS.md D61); prints what moved.
add_test(NAME paper_compare_quick COMMAND make -s -C ${PROJECT_SOURCE_DIR}/paper QUICK=1 CAPSIM=$<TARGET_FILE:capsim> compare)
set_tests_properties(paper_compare_quick PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED paper_quick_stage LABELS "paper;slow")

# The paper's figures fit for print (paper/scripts/plot_style.py, figure_check.py), rebuilt from the QUICK
# stage's runs: no overlapping or off-canvas text, fonts of at least 8 pt at 17 cm, no two panels showing the
# same frame (the checks fail on made-up figures in tests/paper_scripts/figure_check_test.py).
add_test(NAME paper_figures_quick COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures_test.py
                                          $<TARGET_FILE:capsim>)
set_tests_properties(paper_figures_quick PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED paper_quick_stage LABELS "paper;slow")

# The paper stage's scripts on made-up inputs, one unittest run of tests/paper_scripts/*_test.py: the
# run-folder reader, the force smoother and the table writer; the figures' print checks, frame choice and
# the reader of the renderer's colour bar; noise_floor.py and compare.py (a move beyond the floor and a
# category change are reported); the speed-against-error study's metrics on synthetic runs, and the
# presets against their study points (capsim check).
add_test(NAME paper_scripts COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/paper_scripts_test.py
                                    $<TARGET_FILE:capsim>)

# The references of "Beyond the paper" (paper/scripts/shell_theory.py, docs/theory.md): Reissner, Pogorelov,
# Hertz and the constant-volume membrane model against independent closed forms, force balance and volume.
add_test(NAME shell_theory COMMAND /usr/bin/python3 -B -W ignore::RuntimeWarning ${CMAKE_CURRENT_SOURCE_DIR}/shell_theory_test.py)
set_tests_properties(shell_theory PROPERTIES LABELS paper TIMEOUT 300)

# The readings study end to end at the reduced resolution, on its three cheapest readings (the whole
# study, QUICK, is 13 CPU minutes: make -C paper QUICK=1 readings; ARTIFACT.md).
add_test(NAME paper_readings_quick
         COMMAND make -C ${PROJECT_SOURCE_DIR}/paper QUICK=1 CAPSIM=$<TARGET_FILE:capsim> -j2 readings
                 "READINGS=plate-1 c0-110-plate-1 c0-1100-plate-1")
set_tests_properties(paper_readings_quick PROPERTIES TIMEOUT 1200 DEPENDS paper_quick LABELS "paper;slow")

# The best-reading preset's scene files (paper/scenes/PRESET/) against the literal scenes + paper/readings.tsv.
add_test(NAME preset_scenes COMMAND make -s -C ${PROJECT_SOURCE_DIR}/paper check-preset)

# The layer check of the build (scripts/check_layers.py) on made-up trees, then on this tree.
add_test(NAME layers COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py ${CAPSIM_LAYERS_FILE})

# The repository stands alone (scripts/check_references.py): cited deviations defined in paper/DEVIATIONS.md, no
# notes or trackers outside it, every named repository path present; on made-up trees, then on this tree.
add_test(NAME references COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/check_references_test.py)

# The README's two set-up commands: the first installs only scripts/packages/main.txt and builds the binary, the
# second is .ci/run; scripts/setup run with a fake apt-get.
add_test(NAME setup_commands COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/setup_commands_test.py)

# The table of bad inputs (tests/bad_input/cases.tsv), each with its exit status and message.
add_test(NAME bad_input COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.py $<TARGET_FILE:capsim>)
set_tests_properties(bad_input PROPERTIES LABELS bad_input TIMEOUT 900)

# LICENSE, CITATION.cff (CFF 1.2.0 keys and types, parsed with python3-yaml) and the README's How to cite.
add_test(NAME citation COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/citation_test.py)

# Every figure of time or speed in README.md, ARTIFACT.md and docs/ is an entry of docs/measured.json
# (scripts/check_measured_figures.py; scripts/measure_time and scripts/collect_measured.py write the file):
# on made-up documents and run folders, then on this tree.
add_test(NAME measured_figures COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/measured_figures_test.py)

# scripts/dist: the source archive of HEAD with its sha256 and the deposit's metadata; a dirty tree refused.
add_test(NAME dist COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/dist_test.py)

# The cluster workflow (docs/cluster.md): the paper stage's runs, a reading run and `capsim design --launcher srun` on a real one-node SLURM
# cluster (scripts/slurm-local, Debian's slurmctld/slurmd as root), bit for bit against the same runs made here;
# scancel after a checkpoint, then the rerun continues it. Skipped (77) only without the SLURM binaries.
add_test(NAME slurm COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.py $<TARGET_FILE:capsim>)
set_tests_properties(slurm PROPERTIES LABELS "slurm;slow" SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
