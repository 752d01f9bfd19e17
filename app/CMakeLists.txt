# The thin command-line front end. Each command lives in its own cmd_*.cpp; the work is done by
# the module libraries it links.
add_executable(rollbench main.cpp cmd_laws.cpp cmd_verify.cpp cmd_run.cpp cmd_sweep.cpp cmd_merge.cpp cmd_report.cpp cmd_bench.cpp cmd_fabric.cpp
  cmd_export.cpp cmd_import.cpp cmd_biaxial.cpp)
target_link_libraries(rollbench PRIVATE rollbench::laws rollbench_warnings CLI11::CLI11
  rollbench_verification rollbench_assemblies rollbench_sweep rollbench_benchreport)
# `rollbench report` shows the committed decisive results (results/seed000/) of this source tree
target_compile_definitions(rollbench PRIVATE ROLLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(BUILD_TESTING)
  # `rollbench run`: the --csv header is the units.csv list (the sweep's curve names); bad case
  # fields are refused naming field, value and allowed range (app/tests/cli_run.cmake)
  add_test(NAME cli_run_vocabulary
    COMMAND ${CMAKE_COMMAND} -DROLLBENCH=$<TARGET_FILE:rollbench> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_run_work
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_run.cmake)
  set_tests_properties(cli_run_vocabulary PROPERTIES LABELS "assemblies;cli" TIMEOUT 300)
  # bad inputs to every command, one table row each (exit code, message naming field/file/value,
  # no finished-looking output), writes that fail by construction (RLIMIT_FSIZE), a folder in
  # use, a truncated result.json and a failed case under `sweep --resume` (app/tests/robustness.sh)
  add_test(NAME cli_robustness
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/robustness.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/robustness_work)
  set_tests_properties(cli_robustness PROPERTIES LABELS "robustness;cli" TIMEOUT 600)
  if(ROLLBENCH_SANITIZE)
    set_tests_properties(cli_robustness PROPERTIES ENVIRONMENT "ROLLBENCH_ASAN=1")
  endif()
  # a small sweep killed with SIGKILL at three points and resumed equals the uninterrupted one
  # byte for byte, wall times aside (app/tests/kill_resume.sh; about a minute)
  add_test(NAME cli_kill_resume
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/kill_resume.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_work)
  set_tests_properties(cli_kill_resume PROPERTIES LABELS "robustness;cli" TIMEOUT 900)
  # the micro-structure outputs of a small shear run: fabric.csv follows the solver's rows and
  # counts, the snapshot's contact file is measured as the run's last row (app/tests/fabric_cli.sh)
  add_test(NAME cli_fabric
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/fabric_cli.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/fabric_cli_work)
  set_tests_properties(cli_fabric PROPERTIES LABELS "assemblies;cli;fabric" TIMEOUT 300)
  # `rollbench biaxial` on 200 disks: outputs, the consolidated start, alpha raises the peak
  # friction angle, a rerun reuses the finished cases, bad input refused (app/tests/biaxial_cli.sh)
  add_test(NAME cli_biaxial
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/biaxial_cli.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/biaxial_cli_work)
  set_tests_properties(cli_biaxial PROPERTIES LABELS "assemblies;cli;biaxial" TIMEOUT 600)
  # `rollbench verify --engine lammps|liggghts` on a small subset, physics asserted with stated
  # tolerances (app/tests/engines.sh); SKIP (77) when lmp, liggghts or mpirun is missing
  add_test(NAME engines_verify
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/engines.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/engines_work)
  set_tests_properties(engines_verify PROPERTIES LABELS "engines;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
  # one user parameter file in rollbench and in LAMMPS (app/tests/engines_params.sh); SKIP (77) without lmp
  add_test(NAME engines_params
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/engines_params.sh $<TARGET_FILE:rollbench> ${CMAKE_CURRENT_BINARY_DIR}/engines_params_work)
  set_tests_properties(engines_params PROPERTIES LABELS "engines;cli" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

if(BUILD_TESTING)
  # `rollbench export` -> `mpirun -np 2 lmp` -> `rollbench import` on a 400-disk Lees–Edwards case,
  # Z, sigma_gg and tau/P against the spread of 8 rollbench trajectories of the same case
  # (app/tests/engine_export.py states the criterion); the export's and import's refusals first.
  # Exit 77 (SKIP) without lmp or mpirun. About a minute (strain 2, two ranks). The sanitizer
  # build checks memory and undefined behaviour, not statistics: there the ensemble is 2
  # trajectories (ROLLBENCH_EXPORT_ENSEMBLE), each ~10x slower; 8 took over the 600 s timeout.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME engine_export_lammps
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_export.py lammps $<TARGET_FILE:rollbench>
              ${CMAKE_CURRENT_BINARY_DIR}/engine_export_work ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_case.json)
    set_tests_properties(engine_export_lammps PROPERTIES LABELS "engines;cli" TIMEOUT 600 SKIP_RETURN_CODE 77)
    if(ROLLBENCH_SANITIZE)
      # alone on this machine 329 s with the sanitizers (2 trajectories); beside other tests more
      set_tests_properties(engine_export_lammps PROPERTIES ENVIRONMENT "ROLLBENCH_EXPORT_ENSEMBLE=2" TIMEOUT 1200)
    endif()
    add_test(NAME engine_export_liggghts
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_export.py liggghts $<TARGET_FILE:rollbench>
              ${CMAKE_CURRENT_BINARY_DIR}/engine_export_liggghts_work ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_case_walls.json)
    # LIGGGHTS at 2 ranks on this shared 2-core machine: 120 s of the test's 160 s (1 rank: 4.5 s for the same steps)
    set_tests_properties(engine_export_liggghts PROPERTIES LABELS "engines;cli;slow" TIMEOUT 900 SKIP_RETURN_CODE 77)
  endif()
endif()
