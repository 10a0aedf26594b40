# `inlane sweep`: the local engine end to end (resume, a failing scenario, --rerun-failed,
# --status, --collect), the missing-sbatch error, and Slurm for real on a single-node
# cluster the test starts (skipped, never passed, when Slurm or root is missing).
add_test(NAME sweep_local_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/smoke/check_sweep.py
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/sweep_local)
set_tests_properties(sweep_local_smoke PROPERTIES LABELS smoke TIMEOUT 600)

add_test(NAME sweep_cli_no_sbatch
         COMMAND /bin/sh -c "PATH=/nonexistent \"$0\" sweep --routes-dir \"$1/routes\" --scenarios uturn --seeds 1 --engine slurm --out \"$2\"; test $? -eq 2"
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/sweep_no_sbatch)
set_tests_properties(sweep_cli_no_sbatch PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION "sbatch not found on PATH")

# --no-submit: the two scripts and how to submit them, without Slurm.
add_test(NAME sweep_cli_no_submit
         COMMAND /bin/sh -c "\"$0\" sweep --routes-dir \"$1/routes\" --scenarios uturn,uturn-stop --seeds 1-3 --engine slurm --no-submit --chunk 2 --out \"$2\" && grep -x -- '#SBATCH --array=0-8' \"$2/sweep.sbatch\" && grep -q -- '--collect' \"$2/collect.sbatch\""
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/sweep_no_submit)
set_tests_properties(sweep_cli_no_submit PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION "sbatch --dependency=afterany:")

add_test(NAME sweep_slurm
         COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/tests/smoke/slurm/check_sweep_slurm.sh
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/sweep_slurm)
# One cluster at a time (its fixed ports 16817/16818); 77 = skipped (no root or no Slurm).
set_tests_properties(sweep_slurm PROPERTIES LABELS "slurm;smoke" TIMEOUT 1200 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK inlane_slurm_cluster)
