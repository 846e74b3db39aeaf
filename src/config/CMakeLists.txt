# smart_config: every stage's parameters from one JSON configuration file (`--config FILE`).
add_library(smart_config config_keys.cc smart_config.cc)
target_link_libraries(smart_config PUBLIC smart_controllers smart_attention smart_saliency
                      smart_camera
                      nlohmann_json::nlohmann_json)
