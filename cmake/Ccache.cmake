# ccache, where the machine has it (scripts/setup.sh installs it): CI's fresh clones on a machine that keeps its cache
# rebuild in a fraction of the time; without ccache the build is the same, only slower. Paths are hashed relative to
# the folder holding the checkout (and ../shared beside it), so two clones in different folders share the cache.
option(SOSVR_CCACHE "Compile through ccache when it is installed" ON)
find_program(SOSVR_CCACHE_PROGRAM ccache)
if(SOSVR_CCACHE AND SOSVR_CCACHE_PROGRAM)
  get_filename_component(sosvr_ccache_base "${CMAKE_SOURCE_DIR}/.." ABSOLUTE)
  set(sosvr_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${sosvr_ccache_base} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=include_file_mtime,include_file_ctime,time_macros ${SOSVR_CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${sosvr_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${sosvr_launcher})
  message(STATUS "sosvr: compiling through ${SOSVR_CCACHE_PROGRAM} (base ${sosvr_ccache_base})")
endif()
