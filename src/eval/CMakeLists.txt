# Running and judging the closed loop: logs with ground truth, evaluations.
add_library(smart_eval
  run_log.cc
  gnuplot.cc
  vergence_eval.cc
  vergence_parts.cc
  eval_parts.cc
  sweep.cc
  eval_shard.cc
  paper_scenes.cc
  paper_figures.cc
  attention_eval.cc
  preference_eval.cc
  popout_eval.cc
  pursuit_eval.cc
)
target_include_directories(smart_eval PUBLIC ${SMART_SOURCE_DIR})
target_link_libraries(smart_eval PUBLIC smart_config smart_controllers smart_backends smart_attention smart_sim
                      smart_saliency opencv_imgproc nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
