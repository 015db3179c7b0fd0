# core, grouped by area (the folders are the same in include/sosvr/core/ and src/): geometry (the SOS mapping, eye
# cameras, poses, panorama grids and sampling), data (images, datasets and their manifests, CSV, trajectories, Blender
# import, staging and interruption), scenes (the analytic scenes, their ray tracer and ground truth, viewpoints),
# render (the CPU reference renderer, render modes, the knob table, settings and presets), metrics (view metrics and
# quality summaries, plots), playback (sequences' frame rates, the content clock and frame pacing), video (streams read
# and written through FFmpeg, Y'CbCr colour), study (plans, sessions, the rating screen, head motion). One library;
# no GL.
add_library(sos_core STATIC
  src/data/blender_import.cpp
  src/data/blender_sequence.cpp
  src/data/captured_stderr.cpp
  src/data/csv.cpp
  src/data/dataset_files.cpp
  src/data/depth_encoding.cpp
  src/data/exr_header_check.cpp
  src/data/file_io.cpp
  src/data/frame_pattern.cpp
  src/data/image_io.cpp
  src/data/interruption.cpp
  src/data/json_fields.cpp
  src/data/sos_dataset.cpp
  src/data/sos_manifest.cpp
  src/data/sos_texels.cpp
  src/data/sos_texels_files.cpp
  src/data/srgb_image.cpp
  src/data/staging_directory.cpp
  src/data/trajectory.cpp
  src/data/yuv_image.cpp
  src/geometry/eye_camera.cpp
  src/geometry/panorama_grid.cpp
  src/geometry/panorama_pyramid.cpp
  src/geometry/panorama_sampling.cpp
  src/geometry/pose.cpp
  src/geometry/render_geometry.cpp
  src/geometry/sos_mapping.cpp
  src/geometry/sos_params.cpp
  src/geometry/srgb.cpp
  src/metrics/duration_histogram.cpp
  src/metrics/metrics.cpp
  src/playback/content_clock.cpp
  src/playback/frame_rate.cpp
  src/playback/sequence_decoder.cpp
  src/playback/sequence_sources.cpp
  src/metrics/plot.cpp
  src/metrics/quality_summary.cpp
  src/metrics/view_metrics.cpp
  src/metrics/view_quality.cpp
  src/render/knob_sweep.cpp
  src/render/knob_table.cpp
  src/render/parallel_rows.cpp
  src/render/reference_renderer.cpp
  src/render/content_decisions.cpp
  src/render/depth_edges.cpp
  src/render/free_look.cpp
  src/render/hole_fill.cpp
  src/render/text_panel.cpp
  src/render/render_mode.cpp
  src/render/render_presets.cpp
  src/render/render_settings.cpp
  src/render/scene_requirements.cpp
  src/render/splat_tiles.cpp
  src/render/supersampling.cpp
  src/scenes/builtin_scenes.cpp
  src/scenes/ground_truth.cpp
  src/scenes/procedural.cpp
  src/scenes/ray_tracer.cpp
  src/scenes/scene.cpp
  src/scenes/scene_shading.cpp
  src/scenes/sos_source.cpp
  src/scenes/viewpoints.cpp
  src/study/head_motion.cpp
  src/study/interactive_session.cpp
  src/study/rating_prompt.cpp
  src/study/rating_screen.cpp
  src/study/study.cpp
  src/study/study_session.cpp
  src/video/ffmpeg_support.cpp
  src/video/sequence_encoder.cpp
  src/video/video_frame_images.cpp
  src/video/video_reader.cpp
  src/video/video_writer.cpp
  src/video/yuv_conversion.cpp)
add_library(sosvr::core ALIAS sos_core)
target_include_directories(sos_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sos_core
  PUBLIC glm::glm
  PRIVATE sosvr_warnings PkgConfig::OIIO PkgConfig::FFMPEG nlohmann_json::nlohmann_json Threads::Threads)
