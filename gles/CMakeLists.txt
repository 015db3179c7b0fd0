add_library(sos_gles STATIC
  src/buffer.cpp
  src/analysis_reference.cpp
  src/bench_report.cpp
  src/bench_sweep.cpp
  src/capabilities.cpp
  src/closing_pass.cpp
  src/count_reduction.cpp
  src/debug.cpp
  src/depth_submit_pass.cpp
  src/distortion_pass.cpp
  src/extensions.cpp
  src/eye_stats.cpp
  src/eye_targets.cpp
  src/floor_pass.cpp
  src/fragment_counter.cpp
  src/framebuffer.cpp
  src/gpu_dataset.cpp
  src/gl_error.cpp
  src/hidden_area_pass.cpp
  src/hole_fill_pass.cpp
  src/knob_measurement.cpp
  src/merge_pass.cpp
  src/panel_pass.cpp
  src/pass_state.cpp
  src/point_checks.cpp
  src/point_draw.cpp
  src/point_raster.cpp
  src/program.cpp
  src/query.cpp
  src/readback.cpp
  src/render_target.cpp
  src/resolve_pass.cpp
  src/saved_bindings.cpp
  src/self_test.cpp
  src/sequence_player.cpp
  src/sequence_upload.cpp
  src/shader_sources.cpp
  src/sos_renderer.cpp
  src/splat_pass.cpp
  src/sos_uniforms.cpp
  src/stage_timer.cpp
  src/stereo_output.cpp
  src/stereo_screen.cpp
  src/texture.cpp
  src/tile_culling.cpp
  src/vertex_array.cpp
  src/view_evaluation.cpp)
if(SOSVR_HAVE_OPENXR)
  target_sources(sos_gles PRIVATE src/openxr_player.cpp src/openxr_pose_source.cpp src/openxr_poses.cpp)
endif()
add_library(sosvr::gles ALIAS sos_gles)
target_include_directories(sos_gles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_gles PUBLIC sos_core sos_platform PkgConfig::GLESV2 glm::glm nlohmann_json::nlohmann_json PRIVATE sosvr_warnings)

# Every file here is also validated offline as GLSL ES 3.00 (see tests/).
set(SOSVR_SHADER_FILES
  shaders/background_layer.glsl
  shaders/close_mask.frag
  shaders/close_reduce.frag
  shaders/closing_window.glsl
  shaders/count_fragment.frag
  shaders/count_reduce.frag
  shaders/coverage.glsl
  shaders/depth_decoding.glsl
  shaders/distortion.frag
  shaders/distortion.vert
  shaders/eye_projection.glsl
  shaders/eye_ray.glsl
  shaders/floor.frag
  shaders/fullscreen.vert
  shaders/geometry_check.frag
  shaders/hidden_area.frag
  shaders/hidden_area.vert
  shaders/hole_composite.frag
  shaders/hole_pull.frag
  shaders/hole_push.frag
  shaders/panel.frag
  shaders/point_floor.frag
  shaders/point_floor.vert
  shaders/point_id.glsl
  shaders/point_id_check.frag
  shaders/point_id_check.vert
  shaders/point_probe.frag
  shaders/point_probe.vert
  shaders/lookup_merge.frag
  shaders/no_distance.glsl
  shaders/panorama_sampling.glsl
  shaders/resolve.frag
  shaders/resolve_supersampled.frag
  shaders/sos_geometry.glsl
  shaders/splat.frag
  shaders/splat.vert
  shaders/submit_depth.frag
  shaders/yuv_to_rgb.frag
  CACHE INTERNAL "GLSL files of gles/shaders")
sosvr_embed_shaders(sos_gles FILES ${SOSVR_SHADER_FILES})
