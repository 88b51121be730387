add_subdirectory(unit)
add_subdirectory(system)
add_subdirectory(bench)
add_subdirectory(interop)
if(SWARM_FUZZ)
    add_subdirectory(fuzz)
endif()

# The folder tree is the architecture: includes only go down a layer.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit)

# One style: .clang-format.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit)

# Golden runs: swarm-sim's bytes for a few scenarios, captured before issue 26's refactoring.
add_test(NAME golden.SwarmSimWritesTheGoldenBytesOfEveryGoldenRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(golden.SwarmSimWritesTheGoldenBytesOfEveryGoldenRun PROPERTIES LABELS unit TIMEOUT 300)

# Every document the tree cites is in the tree (the design is docs/design.md).
add_test(NAME doc_links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_links PROPERTIES LABELS unit)
