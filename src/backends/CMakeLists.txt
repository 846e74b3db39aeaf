# smart_backends: the one place a head backend is made (simulated head, or the serial head with
# real or rendered cameras), for the smart subcommands and `smart eval` alike. No CLI11 here.
add_library(smart_backends backend_factory.cc)
target_include_directories(smart_backends PUBLIC ${SMART_SOURCE_DIR}/src)
target_link_libraries(smart_backends PUBLIC smart_head PRIVATE smart_sim smart_hw)
