# The simulator: scenarios, the trial loop, the campaign runner.
pecman_add_test(sim_test
  SOURCES scenarios_test.cpp simulation_test.cpp world_options_test.cpp
  DEPS pecman::sim_app
  TIMEOUT 300)

pecman_add_test(campaign_test
  SOURCES campaign_table_test.cpp campaign_pool_test.cpp campaign_summary_test.cpp
  DEPS pecman::sim_app)

# The pecman-sim binary end to end: jobs/shards/resume give the same table.
pecman_add_test(campaign_cli_test
  SOURCES campaign_cli_test.cpp
  DEPS pecman::sim_app
  LABELS integration
  TIMEOUT 600)
target_compile_definitions(campaign_cli_test PRIVATE PECMAN_SIM_EXE="$<TARGET_FILE:pecman-sim>")
add_dependencies(campaign_cli_test pecman-sim)
