# The documentation's command examples (tests/docs/README.md): the extractor's unit test, and
# every example of README.md and docs/*.md run with the release binaries. The latter is not
# run under the sanitizers: it checks the documents, whose programs the other tests sanitize.
add_library(crystals_doc_examples STATIC doc_examples.cpp doc_tables.cpp)
target_link_libraries(crystals_doc_examples PRIVATE crystals_options)
target_include_directories(crystals_doc_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

crystals_add_gtest(docs_extractor_test SOURCES extractor_test.cpp LIBS crystals_doc_examples
                   LABELS docs ASAN)

# readme_assets_test: docs/usage.md's --assets table against what --export-assets writes.
add_executable(docs_examples_test examples_test.cpp readme_assets_test.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/window/test_display.cpp)
target_include_directories(docs_examples_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/window)
target_link_libraries(docs_examples_test PRIVATE crystals_options crystals_doc_examples
                                                 crystals_test_process GTest::gtest
                                                 GTest::gtest_main)
target_compile_definitions(docs_examples_test PRIVATE
                           CRYSTALS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CRYSTALS_BIN="$<TARGET_FILE:crystals>"
                           RESGEN_BIN="$<TARGET_FILE:resgen>"
                           RESREAD_BIN="$<TARGET_FILE_DIR:resgen>/resread")
add_dependencies(docs_examples_test crystals resgen)
add_test(NAME docs_examples_test COMMAND docs_examples_test --gtest_brief=1)
set_tests_properties(docs_examples_test PROPERTIES COST 10 LABELS docs TIMEOUT 900
                                                   WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
