# The documentation's command examples (tests/docs/README.md): the extractor's unit test, and
# every example of README.md and docs/*.md run with the release binaries. The latter is not
# run under the sanitizers: it checks the documents, whose programs the other tests sanitize.
add_library(crystals_doc_examples STATIC doc_examples.cpp doc_tables.cpp)
target_link_libraries(crystals_doc_examples PRIVATE crystals_options)
target_include_directories(crystals_doc_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

crystals_add_gtest(docs_extractor_test SOURCES extractor_test.cpp LIBS crystals_doc_examples
                   LABELS docs ASAN)

# readme_assets_test: docs/usage.md's --assets table against what --export-assets writes.
# crystals_core: test_display.hpp's NonMovable.
crystals_add_gtest(docs_examples_test
                   SOURCES examples_test.cpp readme_assets_test.cpp
                           ${PROJECT_SOURCE_DIR}/tests/window/test_display.cpp
                   LIBS crystals_doc_examples crystals_test_process crystals_core
                   RUNS crystals resgen
                   DEFINITIONS CRYSTALS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               RESREAD_BIN="$<TARGET_FILE_DIR:resgen>/resread"
                   LABELS docs COST 10 TIMEOUT 900)
target_include_directories(docs_examples_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/window)
