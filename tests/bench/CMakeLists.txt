# smart_bench: every speed figure the issues ask for, one Google Benchmark binary.
# Each stage adds a <stage>_bench.cc here.
file(GLOB SMART_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(smart_bench ${SMART_BENCH_SOURCES})
target_link_libraries(smart_bench PRIVATE smart_sim benchmark::benchmark_main)
foreach(lib smart_camera smart_calibration smart_backends smart_saliency smart_attention smart_stereo smart_controllers smart_eval smart_hw_protocol)
  if(TARGET ${lib})
    target_link_libraries(smart_bench PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(smart_bench PRIVATE SMART_DEFAULT_DATA_DIR="${SMART_SOURCE_DIR}")
# The saliency benchmark's peer, cv::saliency::StaticSaliencyFineGrained.
if(TARGET smart_saliency)
  target_link_libraries(smart_bench PRIVATE opencv_saliency)
endif()

# smart_soak: memory over a long closed-loop run (issue 30; scripts/soak runs it on every
# hand-made scene).
if(TARGET smart_backends AND TARGET smart_eval)
  add_executable(smart_soak soak.cc)
  target_link_libraries(smart_soak PRIVATE smart_backends smart_eval smart_controllers CLI11::CLI11)
endif()
