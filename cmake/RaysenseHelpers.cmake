# raysense_library(NAME folder_target DEPS ...): a library from every .cpp in the calling folder.
# Sources are globbed so a new file in a folder joins its target without editing CMake.
function(raysense_library name)
  cmake_parse_arguments(ARG "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  foreach(ex ${ARG_EXCLUDE})
    list(FILTER srcs EXCLUDE REGEX ".*/${ex}$")
  endforeach()
  if(NOT srcs)
    message(STATUS "${name}: no sources yet, skipped")
    return()
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# raysense_test(NAME dir DEPS ...): one Catch2 executable per tests/<dir>, each of its cases a CTest
# test (needs include(Catch) after find_package(Catch2)).
function(raysense_test name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE raysense_test_main ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE
    RAYSENSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAYSENSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One CTest test per Catch2 case (listed from the built executable after each link), so ctest
  # reports cases by name and `ctest -j` spreads them over the cores.
  catch_discover_tests(${name}
    TEST_PREFIX "${name}:"
    # -w NoTests: a CTest entry whose name filter matches no test case fails instead of passing
    # (a ";" in a test name once split it into two entries that ran nothing).
    EXTRA_ARGS --use-colour no -w NoTests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES TIMEOUT 900)
endfunction()

# raysense_embed_presets(TARGET NAMESPACE ns PRESETS a b ... [FOLDER dir] [FUNCTION fn]): embeds
# <folder>/<dir>/<name>.json (dir defaults to "presets") into TARGET as raw string literals
# (ns::detail::<fn>(), fn defaults to embedded_presets), so presets, the standard material library
# and bundled scenes load without the source tree. Re-runs configure when an embedded file changes.
function(raysense_embed_presets target)
  cmake_parse_arguments(ARG "" "NAMESPACE;FOLDER;FUNCTION" "PRESETS" ${ARGN})
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER presets)
  endif()
  if(NOT ARG_FUNCTION)
    set(ARG_FUNCTION embedded_presets)
  endif()
  set(RAYSENSE_EMBED_ENTRIES "")
  foreach(preset ${ARG_PRESETS})
    set(preset_file ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER}/${preset}.json)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_file})
    file(READ ${preset_file} preset_text)
    # A raw string literal with a delimiter no preset contains keeps the JSON byte-exact.
    string(FIND "${preset_text}" ")rs_preset\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${preset_file} contains the raw-string delimiter )rs_preset\"")
    endif()
    string(APPEND RAYSENSE_EMBED_ENTRIES "    {\"${preset}\", R\"rs_preset(${preset_text})rs_preset\"},\n")
  endforeach()
  set(RAYSENSE_EMBED_NAMESPACE ${ARG_NAMESPACE})
  set(RAYSENSE_EMBED_FUNCTION ${ARG_FUNCTION})
  get_filename_component(folder_abs ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER} ABSOLUTE)
  file(RELATIVE_PATH RAYSENSE_EMBED_FOLDER ${PROJECT_SOURCE_DIR} ${folder_abs})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/presets_embedded.cpp.in
                 ${CMAKE_CURRENT_BINARY_DIR}/${ARG_FUNCTION}.cpp @ONLY)
  target_sources(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/${ARG_FUNCTION}.cpp)
endfunction()
