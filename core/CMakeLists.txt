add_library(sos_core STATIC
  src/blender_import.cpp
  src/builtin_scenes.cpp
  src/captured_stderr.cpp
  src/csv.cpp
  src/depth_encoding.cpp
  src/exr_header_check.cpp
  src/eye_camera.cpp
  src/ground_truth.cpp
  src/head_motion.cpp
  src/image_io.cpp
  src/interruption.cpp
  src/json_fields.cpp
  src/knob_sweep.cpp
  src/knob_table.cpp
  src/metrics.cpp
  src/panorama_grid.cpp
  src/panorama_pyramid.cpp
  src/panorama_sampling.cpp
  src/parallel_rows.cpp
  src/plot.cpp
  src/pose.cpp
  src/procedural.cpp
  src/quality_summary.cpp
  src/rating_prompt.cpp
  src/rating_screen.cpp
  src/ray_tracer.cpp
  src/reference_renderer.cpp
  src/render_geometry.cpp
  src/render_mode.cpp
  src/render_presets.cpp
  src/render_settings.cpp
  src/scene.cpp
  src/scene_requirements.cpp
  src/scene_shading.cpp
  src/sos_dataset.cpp
  src/sos_manifest.cpp
  src/sos_mapping.cpp
  src/sos_params.cpp
  src/srgb.cpp
  src/staging_directory.cpp
  src/study.cpp
  src/study_session.cpp
  src/trajectory.cpp
  src/view_metrics.cpp
  src/view_quality.cpp
  src/viewpoints.cpp
  src/yuv_image.cpp)
add_library(sosvr::core ALIAS sos_core)
target_include_directories(sos_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_core
  PUBLIC glm::glm
  PRIVATE sosvr_warnings PkgConfig::OIIO nlohmann_json::nlohmann_json Threads::Threads)
