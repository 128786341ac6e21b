# raysense_cli: the command implementations (so tests can link them); raysense: the executable.
# Commands whose library folder does not exist yet are left out of the build.
# The learning command (`train`, LibTorch) lives in a sibling executable `raysense-learn` that
# `raysense` execs for it, so no other command pays ~0.3-1 s for loading LibTorch at start-up.
set(cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_scene.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cmd_rcs.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli_checks.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_dataset.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sweep.cpp ${CMAKE_CURRENT_SOURCE_DIR}/learn_dispatch.cpp)
set(cli_deps raysense_pipeline)
set(cli_defs RAYSENSE_HAVE_RENDER)
if(TARGET raysense_lwir)
  list(APPEND cli_defs RAYSENSE_HAVE_LWIR)
endif()
if(TARGET raysense_atmosphere AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_atten.cpp)
  list(APPEND cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_atten.cpp)
  list(APPEND cli_deps raysense_atmosphere)
  list(APPEND cli_defs RAYSENSE_HAVE_ATTEN)
endif()
if(TARGET raysense_validation)
  list(APPEND cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_validate.cpp)
  list(APPEND cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_radio_check.cpp)
  list(APPEND cli_deps raysense_validation)
  list(APPEND cli_defs RAYSENSE_HAVE_VALIDATION)
  # `validate realism` (the realism metrics against real frames) when its file is in the tree.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_validate_realism.cpp)
    list(APPEND cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_validate_realism.cpp)
    list(APPEND cli_defs RAYSENSE_HAVE_VALIDATE_REALISM)
  endif()
endif()
set(have_recognition OFF)
if(TARGET raysense_recognition AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_recognition.cpp)
  set(have_recognition ON)
  list(APPEND cli_deps raysense_recognition)
  list(APPEND cli_defs RAYSENSE_HAVE_RECOGNITION)
endif()
add_library(raysense_cli_core STATIC ${cli_srcs})
target_include_directories(raysense_cli_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raysense_cli_core PUBLIC ${cli_deps} CLI11::CLI11)
target_compile_definitions(raysense_cli_core PUBLIC ${cli_defs})
# `raysense bench`'s default scene is compiled in: no source-tree path in the executable.
raysense_embed_presets(raysense_cli_core NAMESPACE raysense::cli FOLDER ../../scenes/examples
  FUNCTION embedded_scenes PRESETS street)

# The recognition commands twice: without LibTorch for `raysense`, with it for `raysense-learn`.
set(main_libs raysense_cli_core)
set(full_libs raysense_cli_core)
if(have_recognition)
  set(rec_cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmd_recognition.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_svm.cpp)
  add_library(raysense_cli_recognition STATIC ${rec_cli_srcs})
  target_link_libraries(raysense_cli_recognition PUBLIC raysense_cli_core)
  set(main_libs raysense_cli_recognition)
  set(full_libs raysense_cli_recognition)
  if(TARGET raysense_recognition_cnn)
    add_library(raysense_cli_learn STATIC ${rec_cli_srcs})
    target_link_libraries(raysense_cli_learn PUBLIC raysense_cli_core raysense_recognition_cnn)
    target_compile_definitions(raysense_cli_learn PRIVATE RAYSENSE_HAVE_CNN)
    set(full_libs raysense_cli_learn)
  endif()
endif()
add_library(raysense_cli INTERFACE)  # every command, as the user sees them (tests)
target_link_libraries(raysense_cli INTERFACE ${full_libs})

add_executable(raysense main.cpp)
target_link_libraries(raysense PRIVATE ${main_libs})
set_target_properties(raysense PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(TARGET raysense_cli_learn)
  add_executable(raysense-learn main.cpp)
  target_link_libraries(raysense-learn PRIVATE raysense_cli_learn)
  target_compile_definitions(raysense-learn PRIVATE RAYSENSE_LEARN_EXE)
  set_target_properties(raysense-learn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(raysense PRIVATE RAYSENSE_LEARN_DISPATCH)
  add_dependencies(raysense raysense-learn)  # `raysense train` needs its sibling
endif()
