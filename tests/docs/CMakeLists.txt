# The docs name only paths that exist (doc_paths.sh).
add_test(NAME docs/every-path-named-in-the-docs-exists COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths.sh ${KIT_ROOT})
set_tests_properties(docs/every-path-named-in-the-docs-exists PROPERTIES LABELS docs)
