# shared/infra: support code every part may use (onboard, central, tools).
# Plain C++20; infra_yaml adds only yaml-cpp, so both build for aarch64.
#   pecman::infra       readRegularFile (regular files only, a size cap),
#                       printable() for untrusted text in messages
#   pecman::infra_yaml  parseYaml / loadYamlFile: the one strict YAML entry
#                       point (duplicate keys refused at any depth)
# infra only includes shared/core/result.hpp (header-only), so pecman::core
# may link it without a cycle.
find_package(yaml-cpp REQUIRED)

pecman_add_library(infra
  SOURCES file_input.cpp text.cpp)

pecman_add_library(infra_yaml
  SOURCES yaml_document.cpp
  DEPS pecman::infra yaml-cpp)
