# libFuzzer harnesses of every file format the project reads (issue 30): ICA filters, memory,
# calibration, configuration. libFuzzer needs clang and the project compiler may be GCC, so each
# harness and the reader sources it tests are compiled by clang here, instrumented with ASan and
# UBSan, in the Release tree only (a sanitizer tree would mix two ASan runtimes). Each runs for a
# bounded time from its committed corpus (corpus/FORMAT, read only: new units go to the build
# tree), label fuzz_nosan like the protocol parser's.
find_program(SMART_CLANGXX clang++)
if(NOT SMART_CLANGXX OR SMART_SANITIZE)
  return()
endif()

set(src ${SMART_SOURCE_DIR}/src)
set(core_sources ${src}/core/error.cc ${src}/core/file_read.cc ${src}/core/atomic_file.cc
                 ${src}/core/image_io.cc)
set(flags -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -I${src}
          -I${SMART_SOURCE_DIR} -I${CMAKE_CURRENT_SOURCE_DIR} -I${EIGEN3_INCLUDE_DIR})
foreach(dir ${OpenCV_INCLUDE_DIRS})
  list(APPEND flags -I${dir})
endforeach()
list(APPEND flags "-DSMART_DEFAULT_DATA_DIR=\"${SMART_SOURCE_DIR}\"")

# smart_fuzz_object(SOURCE OUT_VAR): SOURCE compiled by clang with the fuzzers' flags once, for
# every harness that links it (the core sources went into all five before: 36 compilations for
# 21 files), its headers tracked through a depfile.
function(smart_fuzz_object source out_var)
  file(RELATIVE_PATH rel ${SMART_SOURCE_DIR} ${source})
  string(REPLACE "/" "_" stem ${rel})
  set(object ${CMAKE_CURRENT_BINARY_DIR}/objects/${stem}.o)
  get_property(made GLOBAL PROPERTY smart_fuzz_object_${stem})
  if(NOT made)
    set_property(GLOBAL PROPERTY smart_fuzz_object_${stem} TRUE)
    add_custom_command(
      OUTPUT ${object}
      COMMAND ${SMART_CLANGXX} ${flags} -c ${source} -MD -MF ${object}.d -o ${object}
      DEPENDS ${source}
      DEPFILE ${object}.d
      COMMENT "clang (fuzzers): ${rel}"
      VERBATIM)
  endif()
  set(${out_var} ${object} PARENT_SCOPE)
endfunction()

# smart_add_fuzzer(NAME MAX_LEN RUNS sources... LIBS -lname...): RUNS inputs from seed 1, 10-40 s
# each here; an input that takes over 10 s is a failure (a hang). The run also stops after 90 s
# (-max_total_time), well below the test's timeout. The mutations are not the same on every run:
# the input file's name holds the process id, which reaches the coverage through error messages.
# Some runs find inputs that are slow but are not hangs: OpenCV took 2-4 s on YAML files of
# several documents under the sanitizers. Worse, a file OpenCV's parser loops on leaves the
# calibration reader's abandoned parse thread spinning (openFileStorageWithin). Such runs took
# 100-165 s in a Release ctest and once over 180 s. The working corpus starts empty on every run,
# as in CI: one kept from earlier runs had grown such inputs.
function(smart_add_fuzzer name max_len runs)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(binary ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzz)
  set(objects)
  foreach(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cc ${ARG_UNPARSED_ARGUMENTS} ${core_sources})
    smart_fuzz_object(${source} object)
    list(APPEND objects ${object})
  endforeach()
  add_custom_command(
    OUTPUT ${binary}
    COMMAND ${SMART_CLANGXX} ${flags} ${objects} ${ARG_LIBS} -lopencv_imgcodecs -lopencv_core
            -lfmt -o ${binary}
    DEPENDS ${objects}
    COMMENT "clang libFuzzer: ${name}_fuzz"
    VERBATIM)
  add_custom_target(${name}_fuzzer ALL DEPENDS ${binary})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  add_test(NAME ${name}_fuzz
           COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && exec '${binary}' -runs=${runs} -seed=1 -timeout=10 -max_total_time=90 \
-max_len=${max_len} -artifact_prefix='${CMAKE_CURRENT_BINARY_DIR}/${name}-' '${work}' \
'${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}'")
  set_tests_properties(${name}_fuzz PROPERTIES LABELS fuzz_nosan TIMEOUT 240)
endfunction()

smart_add_fuzzer(ica_filters 65536 20000 ${src}/saliency/ica_filters.cc)
smart_add_fuzzer(memory_file 131072 60000 ${src}/attention/memory_file.cc
                 ${src}/attention/preference_memory.cc ${src}/attention/hierarchical_art.cc
                 ${src}/attention/fuzzy_art.cc LIBS -lz)
smart_add_fuzzer(calibration_file 16384 20000 ${src}/calibration/calibration_file.cc)
smart_add_fuzzer(config_file 16384 30000 ${src}/config/smart_config.cc ${src}/config/config_keys.cc
                 ${src}/saliency/saliency_params.cc ${SMART_SOURCE_DIR}/controllers/vergence_params.cc
                 ${src}/camera/camera_model.cc ${src}/camera/lens_model.cc
                 ${src}/camera/sensor_model.cc ${src}/attention/fuzzy_art.cc
                 ${src}/attention/preference_memory.cc ${src}/attention/hierarchical_art.cc
                 LIBS -lopencv_imgproc)
