# libFuzzer targets for the readers (scripts/fuzz.sh builds and runs them).
# A separate project built with clang (-fsanitize=fuzzer,address,undefined):
# only the sources the readers need are compiled, not the whole library.
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
cmake_minimum_required(VERSION 3.20)
project(kicktrack_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# -O1 with line tables: what libFuzzer's documentation recommends for speed of the
# build and of the search, with file:line in every sanitizer report.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Fuzz)
endif()
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -gline-tables-only")
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
set(KT ${CMAKE_CURRENT_SOURCE_DIR}/../src/kicktrack)
set(SAN -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# The reader sources, compiled once with coverage instrumentation.
add_library(kt_readers STATIC
  ${KT}/core/error.cpp ${KT}/core/require.cpp
  ${KT}/io/column_spec.cpp ${KT}/io/detect_format.cpp ${KT}/io/hex_codec.cpp ${KT}/io/input_file.cpp
  ${KT}/io/json_text.cpp ${KT}/io/line_parser.cpp ${KT}/io/read_csv.cpp ${KT}/io/read_icm20649_hex.cpp ${KT}/io/read_recording.cpp
  ${KT}/io/read_results.cpp ${KT}/io/read_settings.cpp ${KT}/io/read_table.cpp ${KT}/io/read_xio_csv.cpp
  ${KT}/io/recording_checks.cpp ${KT}/io/text_scan.cpp
  ${KT}/validate/tracker_reader.cpp
  ${KT}/calib/calibration_json.cpp ${KT}/calib/accel_fit.cpp)
target_include_directories(kt_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(kt_readers PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(kt_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
target_link_options(kt_readers PUBLIC -fsanitize=address,undefined)

function(kt_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE kt_readers)
  target_compile_options(${name} PRIVATE ${SAN})
  target_link_options(${name} PRIVATE ${SAN})
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

kt_fuzzer(fuzz_read_auto fuzz_read_recording.cpp KT_FUZZ_FORMAT=Auto)
kt_fuzzer(fuzz_read_hex fuzz_read_recording.cpp KT_FUZZ_FORMAT=Icm20649Hex)
kt_fuzzer(fuzz_read_xio fuzz_read_recording.cpp KT_FUZZ_FORMAT=XioCsv)
kt_fuzzer(fuzz_read_csv fuzz_read_recording.cpp KT_FUZZ_FORMAT=Csv)
kt_fuzzer(fuzz_line_parser fuzz_line_parser.cpp)
kt_fuzzer(fuzz_tracker fuzz_tracker.cpp)
kt_fuzzer(fuzz_kicks_json fuzz_kicks_json.cpp)
kt_fuzzer(fuzz_calibration_json fuzz_calibration_json.cpp)
