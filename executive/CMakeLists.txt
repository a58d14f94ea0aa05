# tactex::executive - the behavior-tree engine. Depends on tinyxml2 (XML) and SQLite (logger).
add_library(tactex_executive
  src/status.cpp
  src/value.cpp
  src/convert.cpp
  src/blackboard.cpp
  src/script_lexer.cpp
  src/script_parser.cpp
  src/script.cpp
  src/tree_context.cpp
  src/tree_node.cpp
  src/tree.cpp
  src/xml_document.cpp
  src/tree_library.cpp
  src/tree_builder.cpp
  src/factory.cpp
  src/tree_model.cpp
  src/builtin_controls.cpp
  src/builtin_decorators.cpp
  src/builtin_leaves.cpp
  src/builtin_registry.cpp
  src/json.cpp
  src/loggers.cpp
  src/sqlite_logger.cpp
)
add_library(tactex::executive ALIAS tactex_executive)
target_include_directories(tactex_executive PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tactex_executive
  PUBLIC Threads::Threads
  PRIVATE PkgConfig::TINYXML2 SQLite::SQLite3 ${CMAKE_DL_LIBS})
