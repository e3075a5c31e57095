# One libFuzzer executable per fuzz_*.cpp (REEBDEX_FUZZ=ON only; run them with scripts/fuzz).
file(GLOB REEBDEX_FUZZ_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(fuzz_file ${REEBDEX_FUZZ_FILES})
  get_filename_component(fuzz_name ${fuzz_file} NAME_WE)
  add_executable(${fuzz_name} ${fuzz_file})
  target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${fuzz_name} PRIVATE reebdex_core)
endforeach()

# The asset formats are read in the reader process: this build's, found by its compiled-in path.
add_dependencies(fuzz_asset_reader reebdex-reader)

# The request bodies' parsers and the name checks they feed, compiled from their own files: the
# rest of reebdex_api and reebdex_storage (cpp-httplib, SQLite) would only slow the build.
target_sources(fuzz_request_json PRIVATE ${CMAKE_SOURCE_DIR}/api/collection_request.cpp
               ${CMAKE_SOURCE_DIR}/api/json_body.cpp
               ${CMAKE_SOURCE_DIR}/api/settings_json.cpp
               ${CMAKE_SOURCE_DIR}/api/url_text.cpp
               ${CMAKE_SOURCE_DIR}/storage/name_validation.cpp
               ${CMAKE_SOURCE_DIR}/storage/model_payload.cpp)
target_link_libraries(fuzz_request_json PRIVATE nlohmann_json::nlohmann_json)

# The request heads the daemon judges itself, before cpp-httplib (api/request_head.cpp).
target_sources(fuzz_request_head PRIVATE ${CMAKE_SOURCE_DIR}/api/request_head.cpp)

# Labels files' CSV through libcsv (server/csv_text.cpp), the command line's one parser of given
# files besides the mesh readers.
target_sources(fuzz_csv_text PRIVATE ${CMAKE_SOURCE_DIR}/server/csv_text.cpp)
target_link_libraries(fuzz_csv_text PRIVATE ${LIBCSV_LIBRARY})
target_include_directories(fuzz_csv_text PRIVATE ${LIBCSV_INCLUDE_DIR})

# The records of the charts companion and the snapshot file (storage/chart_set_record.cpp), read
# from a file beside the index at each start: compiled from their own file, as above.
target_sources(fuzz_chart_set_record PRIVATE ${CMAKE_SOURCE_DIR}/storage/chart_set_record.cpp)
target_link_libraries(fuzz_chart_set_record PRIVATE ZLIB::ZLIB)
