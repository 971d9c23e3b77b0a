# shared/infra: support code every part may use (onboard, central, tools).
# Plain C++20; infra_yaml adds only libyaml (C), so both build for aarch64.
#   pecman::infra       readRegularFile (regular files only, a size cap),
#                       printable() for untrusted text in messages
#   pecman::infra_yaml  parseYaml / loadYamlFile: the one strict YAML entry
#                       point (duplicate keys refused at any depth), the
#                       document model (YamlDocument / YamlNode) and the
#                       shared scalar conversions (yaml_scalar.hpp)
# infra only includes shared/core/result.hpp (header-only), so pecman::core
# may link it without a cycle.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET GLOBAL yaml-0.1)  # Debian libyaml-dev

pecman_add_library(infra
  SOURCES file_input.cpp text.cpp)

pecman_add_library(infra_yaml
  SOURCES yaml_document.cpp yaml_builder.cpp yaml_node.cpp yaml_scalar.cpp
  DEPS pecman::infra
  PRIVATE_DEPS PkgConfig::LIBYAML)
