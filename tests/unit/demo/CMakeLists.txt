# tools/demo: the YAML tree and emitter of the generated configs.
pecman_add_test(demo_yaml_test
  SOURCES demo_yaml_test.cpp
  DEPS pecman::demo_yaml pecman::infra_yaml)
