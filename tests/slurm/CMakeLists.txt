# A real single-node Slurm cluster (munge, slurmctld, slurmd from Debian's slurm-wlm) started by
# the test itself in a temporary folder, bound to loopback, and stopped at the end. It runs a
# small sweep with --backend slurm, compares it with --backend local, cancels one array task and
# resumes. Skipped (exit 77) where Slurm cannot start, e.g. without root. About a minute.
if(NOT TARGET dynobs)
  return()
endif()
add_test(NAME SlurmCluster.SweepMatchesLocalAndResumesACancelledTask
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:dynobs>)
set_tests_properties(SlurmCluster.SweepMatchesLocalAndResumesACancelledTask
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS slurm)
