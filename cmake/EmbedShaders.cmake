# sosvr_embed_shaders(TARGET ... FILES ...) compiles the listed GLSL files into TARGET as a name → source table
# (sosvr::gles::embeddedShaderSource), regenerated whenever a shader file changes. No GLSL is pasted into C++.
set(SOSVR_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_shaders_script.cmake)

function(sosvr_embed_shaders target)
  cmake_parse_arguments(ARG "" "" "FILES" ${ARGN})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  set(inputs "")
  foreach(file IN LISTS ARG_FILES)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  string(REPLACE ";" "|" inputs_arg "${inputs}")
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} "-DINPUTS=${inputs_arg}" -P ${SOSVR_EMBED_SCRIPT}
    DEPENDS ${inputs} ${SOSVR_EMBED_SCRIPT}
    COMMENT "Embedding GLSL shaders"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
