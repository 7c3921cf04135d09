# Fuzz targets of the readers and of cage validation + coordinates. With GREENCAGE_FUZZ (clang)
# each is a libFuzzer executable (tests/fuzz/run_fuzzers.sh runs them); otherwise each gets a
# main that replays the files it is given. Either way ctest runs every target once on each file
# of its seed corpus (corpus/NAME/, reproducers of fixed crashes included) as a regression test.
set(GREENCAGE_FUZZ_TARGETS obj gltf cage2 points scene_json image coordinates)

set(fuzz_executables "")
foreach(name IN LISTS GREENCAGE_FUZZ_TARGETS)
  set(target fuzz_${name})
  if(GREENCAGE_FUZZ)
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${target} PRIVATE greencage_core)
  file(GLOB corpus_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  list(SORT corpus_files)
  add_test(NAME fuzz_corpus_${name} COMMAND ${target} ${corpus_files})
  list(APPEND fuzz_executables ${target})
endforeach()

# `cmake --build BUILD --target fuzzers` builds the targets only.
add_custom_target(fuzzers DEPENDS ${fuzz_executables})

# The list run_fuzzers.sh reads: the targets of a libFuzzer build, one per line.
if(GREENCAGE_FUZZ)
  list(JOIN GREENCAGE_FUZZ_TARGETS "\n" fuzz_list)
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz_targets.txt "${fuzz_list}\n")
else()
  file(REMOVE ${CMAKE_BINARY_DIR}/fuzz_targets.txt)
endif()
