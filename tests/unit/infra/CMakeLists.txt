# shared/infra: file input, printable messages, the strict YAML entry point.
pecman_add_test(infra_test
  SOURCES file_input_test.cpp yaml_document_test.cpp yaml_model_test.cpp yaml_scalar_test.cpp
  DEPS pecman::infra pecman::infra_yaml)
