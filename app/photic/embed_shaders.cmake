# Turns the GLSL files of shaders/ into one header of string constants, so the
# photic executable carries its shaders and never searches for the folder.
# Run as: cmake -DOUTPUT=<header> -DSHADERS="<file;file>" -P embed_shaders.cmake
set(text "// Generated from shaders/ by app/photic/embed_shaders.cmake. Do not edit.\n#pragma once\n\n")
foreach(file ${SHADERS})
  get_filename_component(name ${file} NAME)
  string(MAKE_C_IDENTIFIER ${name} id)
  file(READ ${file} source)
  string(APPEND text "inline constexpr const char* kShader_${id} = R\"photic_glsl(${source})photic_glsl\";\n\n")
endforeach()
# Rewritten only when it changes, so an unrelated rebuild recompiles nothing.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUTPUT} "${text}")
endif()
