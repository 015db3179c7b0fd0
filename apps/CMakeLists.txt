add_executable(sosvr
  sosvr/analyze_command.cpp
  sosvr/bench_command.cpp
  sosvr/cli_values.cpp
  sosvr/eval_command.cpp
  sosvr/headset_display.cpp
  sosvr/hmd_command.cpp
  sosvr/import_blender_command.cpp
  sosvr/main.cpp
  sosvr/make_scene_command.cpp
  sosvr/probe_command.cpp
  sosvr/progress_bar.cpp
  sosvr/render_command.cpp
  sosvr/render_knobs.cpp
  sosvr/soak_command.cpp
  sosvr/study_command.cpp
  sosvr/study_run.cpp)
target_link_libraries(sosvr PRIVATE sos_core sos_platform sos_gles sos_hmd CLI11::CLI11 nlohmann_json::nlohmann_json sosvr_warnings)
