# libFuzzer targets for every parser (configure with clang and -DSOSVR_FUZZ=ON; scripts/fuzz.sh does it all). The
# project's code is built with ASan + UBSan + fuzzer coverage; each target links the fuzzer's main.
foreach(target IN ITEMS fuzz_blender_manifest fuzz_capture fuzz_csv fuzz_hid_reports fuzz_image fuzz_knobs_json fuzz_raw_yuv fuzz_sos_manifest
                       fuzz_usbmon fuzz_viewer_profile)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sos_core sos_hmd sosvr_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
