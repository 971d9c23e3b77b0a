# The Monte-Carlo campaign as a Slurm job array on a single-node Slurm started
# by the test itself, and the same shards without Slurm (tools/slurm/,
# docs/SLURM.md). Needs root and slurm-wlm, munge, parallel
# (tools/lib/packages.d/slurm.sh); fails, never skips, when they are missing.
if(TARGET pecman-sim)
  add_test(NAME slurm_campaign_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh
                   $<TARGET_FILE:pecman-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_campaign_test PROPERTIES LABELS integration TIMEOUT 420)
endif()
